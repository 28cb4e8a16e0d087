// Temporary file + fsync + rename, with cleanup on every error path.
#include "atomic_write.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <stdexcept>

namespace derive {
namespace {

long failure_budget = -1;

std::string folder_of(const std::string& path) {
    std::size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

void write_all(int fd, const std::string& data, const std::string& path) {
    std::size_t done = 0;
    while (done < data.size()) {
        std::size_t chunk = data.size() - done;
        if (failure_budget >= 0) {
            if (failure_budget == 0) throw OutputError(path + ": write failed (injected failure)");
            chunk = std::min<std::size_t>(chunk, static_cast<std::size_t>(failure_budget));
        }
        ssize_t n = ::write(fd, data.data() + done, chunk);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw OutputError(path + ": write failed: " + std::strerror(errno));
        }
        done += static_cast<std::size_t>(n);
        if (failure_budget >= 0) failure_budget -= n;
    }
}

}  // namespace

void inject_write_failure_after(long bytes) { failure_budget = bytes; }

void write_files_atomically(const std::vector<OutputFile>& files) {
    std::vector<std::string> temps;
    auto cleanup = [&] {
        for (const auto& t : temps) ::unlink(t.c_str());
    };
    try {
        for (const auto& f : files) {
            std::string templ = folder_of(f.path) + "/.derive-tmp-XXXXXX";
            std::vector<char> name(templ.begin(), templ.end());
            name.push_back('\0');
            int fd = ::mkstemp(name.data());
            if (fd < 0) throw OutputError(f.path + ": cannot create a file in " + folder_of(f.path) + ": " + std::strerror(errno));
            temps.emplace_back(name.data());
            try {
                write_all(fd, f.content, f.path);
                if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0)
                    throw OutputError(f.path + ": cannot flush: " + std::strerror(errno));
            } catch (...) {
                ::close(fd);
                throw;
            }
            if (::close(fd) != 0) throw OutputError(f.path + ": cannot close: " + std::strerror(errno));
        }
        for (std::size_t i = 0; i < files.size(); ++i) {
            if (::rename(temps[i].c_str(), files[i].path.c_str()) != 0)
                throw OutputError(files[i].path + ": cannot replace: " + std::strerror(errno));
            temps[i].clear();
        }
    } catch (...) {
        cleanup();
        throw;
    }
}

}  // namespace derive
