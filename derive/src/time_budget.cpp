// Watchdog thread and time-limited child processes.
#include "time_budget.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace derive {

std::string symbolic_budget_message(double seconds, const std::string& stage) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", seconds);
    return std::string("the symbolic (Lagrangian) derivation of this model passed its time budget of ") + buf + " s" +
           (stage.empty() ? "" : " while deriving " + stage) +
           " (its size grows as 2^joints): derive generate uses the recursive formulation for tree-form models; or raise --max-seconds";
}

struct Watchdog::State {
    std::mutex m;
    std::condition_variable cv;
    bool disarmed = false;
    std::thread thread;
};

Watchdog::Watchdog(double seconds, std::string message) : state_(new State) {
    if (seconds <= 0) return;
    State* s = state_;
    s->thread = std::thread([s, seconds, message = std::move(message)] {
        std::unique_lock<std::mutex> lock(s->m);
        if (s->cv.wait_for(lock, std::chrono::duration<double>(seconds), [s] { return s->disarmed; })) return;
        std::fprintf(stderr, "%s\n", message.c_str());
        std::fflush(stderr);
        std::_Exit(2);
    });
}

void Watchdog::disarm() {
    {
        std::lock_guard<std::mutex> lock(state_->m);
        state_->disarmed = true;
    }
    state_->cv.notify_all();
    if (state_->thread.joinable()) state_->thread.join();
}

Watchdog::~Watchdog() {
    disarm();
    delete state_;
}

std::optional<std::string> run_in_child(double seconds, const std::function<std::string()>& work) {
    int fds[2];
    if (::pipe(fds) != 0) return std::nullopt;
    std::fflush(nullptr);
    pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return std::nullopt;
    }
    if (pid == 0) {
        ::close(fds[0]);
        int status = 1;
        try {
            std::string text = work();
            std::size_t done = 0;
            while (done < text.size()) {
                ssize_t n = ::write(fds[1], text.data() + done, text.size() - done);
                if (n <= 0) break;
                done += static_cast<std::size_t>(n);
            }
            status = done == text.size() ? 0 : 1;
        } catch (...) {
        }
        ::close(fds[1]);
        std::_Exit(status);
    }
    ::close(fds[1]);
    std::string text;
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    bool timed_out = false;
    for (;;) {
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) {
            timed_out = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        int r = ::poll(&p, 1, static_cast<int>(left));
        if (r < 0) continue;
        if (r == 0) {
            timed_out = true;
            break;
        }
        char buf[1 << 16];
        ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n <= 0) break;
        text.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    if (timed_out) ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (timed_out || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
    return text;
}

}  // namespace derive
