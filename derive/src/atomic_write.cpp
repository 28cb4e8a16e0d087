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
        // Several files (a C header and its source) change together or not at all: each existing
        // target is first kept under a second name (a hard link), so that when a later rename
        // fails the earlier ones are undone.
        std::vector<std::string> kept(files.size());
        for (std::size_t i = 0; files.size() > 1 && i < files.size(); ++i) {
            if (::access(files[i].path.c_str(), F_OK) != 0) continue;
            std::string k = temps[i] + "-kept";
            if (::link(files[i].path.c_str(), k.c_str()) == 0) kept[i] = k;
        }
        std::size_t renamed = 0;
        try {
            for (; renamed < files.size(); ++renamed) {
                if (::rename(temps[renamed].c_str(), files[renamed].path.c_str()) != 0)
                    throw OutputError(files[renamed].path + ": cannot replace: " + std::strerror(errno));
                temps[renamed].clear();
            }
        } catch (...) {
            for (std::size_t i = 0; i < renamed; ++i) {
                if (!kept[i].empty()) ::rename(kept[i].c_str(), files[i].path.c_str());
                else ::unlink(files[i].path.c_str());
                kept[i].clear();
            }
            for (const auto& k : kept)
                if (!k.empty()) ::unlink(k.c_str());
            throw;
        }
        for (const auto& k : kept)
            if (!k.empty()) ::unlink(k.c_str());
    } catch (...) {
        cleanup();
        throw;
    }
}

}  // namespace derive
