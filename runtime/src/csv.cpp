// Trajectory → CSV text; temp-file-and-rename writing.
#include "derive_runtime/csv.hpp"

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace derive_runtime {

namespace {

// Temporary files `<name>.tmp-<pid>` next to `path` whose process is gone (killed before it
// could rename or remove them): removed, so that no kill leaves litter for good.
void remove_stale_temporaries(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
    const std::string prefix = (slash == std::string::npos ? path : path.substr(slash + 1)) + ".tmp-";
    DIR* d = ::opendir(dir.c_str());
    if (!d) return;
    while (const dirent* e = ::readdir(d)) {
        std::string name = e->d_name;
        if (name.rfind(prefix, 0) != 0) continue;
        std::string digits = name.substr(prefix.size());
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
        const pid_t pid = static_cast<pid_t>(std::stol(digits));
        if (pid == ::getpid()) continue;
        if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
        std::remove((dir + "/" + name).c_str());
    }
    ::closedir(d);
}

}  // namespace

std::string format_time(double t) {
    // The shortest text that reads back as the same double: 0.03, not 0.029999999999999999.
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, t);
    return std::string(buf, r.ptr);
}

std::string trajectory_csv(const ModelInfo& info, const Trajectory& trajectory) {
    std::string out = "t";
    for (const auto& c : info.coordinates) out += "," + c;
    for (const auto& c : info.coordinates) out += ",d" + c;
    for (const auto& u : info.inputs) out += "," + u;
    out += "\n";
    char buf[32];
    for (std::size_t k = 0; k < trajectory.t.size(); ++k) {
        out += format_time(trajectory.t[k]);
        for (double v : trajectory.x[k]) {
            std::snprintf(buf, sizeof buf, ",%.17g", v);
            out += buf;
        }
        for (double v : trajectory.u[k]) {
            std::snprintf(buf, sizeof buf, ",%.17g", v);
            out += buf;
        }
        out += "\n";
    }
    return out;
}

void write_file_atomically(const std::string& path, const std::string& text) {
    remove_stale_temporaries(path);
    std::string temp = path + ".tmp-" + std::to_string(::getpid());
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
    bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    ok = std::fflush(f) == 0 && ok;
    ok = ::fsync(::fileno(f)) == 0 && ok;
    ok = std::fclose(f) == 0 && ok;
    if (!ok || std::rename(temp.c_str(), path.c_str()) != 0) {
        int err = errno;
        std::remove(temp.c_str());
        throw std::runtime_error(path + ": cannot write: " + std::strerror(err));
    }
}

}  // namespace derive_runtime
