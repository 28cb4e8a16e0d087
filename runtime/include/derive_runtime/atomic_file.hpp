// Writing output files whole or not at all, as a Unix tool does: the one writer of derive's
// outputs (header, reports, model files) and of the runtime's CSV files. Header-only so that
// the generator uses it without linking the runtime.
#pragma once

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace derive_runtime {

/// One output file, produced in memory before anything touches the disk.
struct FileText {
    std::string path;
    std::string text;
};

/// Raised when an output cannot be written; existing files are then left as they were.
class FileWriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

namespace atomic_file_detail {

inline std::string folder_of(const std::string& path) {
    std::size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

inline std::string base_of(const std::string& path) {
    std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// The file a path names once its symbolic links are followed, existing or not (a dangling
/// link names the file it would create): replacing that file keeps the links.
inline std::string follow_links(std::string path) {
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st;
        if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
        std::vector<char> buf(4096);
        ssize_t n = ::readlink(path.c_str(), buf.data(), buf.size());
        if (n < 0 || static_cast<std::size_t>(n) == buf.size()) throw FileWriteError(path + ": cannot read the symbolic link: " + std::strerror(errno));
        std::string target(buf.data(), static_cast<std::size_t>(n));
        path = target[0] == '/' ? target : folder_of(path) + "/" + target;
    }
    throw FileWriteError(path + ": too many levels of symbolic links");
}

/// `<name>.tmp-<pid>`: the new text before its rename; `<name>.old-<pid>`: the previous file,
/// kept while several files are renamed so that a failed rename can undo the earlier ones.
inline std::string sibling(const std::string& target, const char* kind) {
    return folder_of(target) + "/" + base_of(target) + kind + std::to_string(::getpid());
}

/// Temporaries `<name>.tmp-<pid>` and `<name>.old-<pid>` of `target` whose process no longer
/// exists (killed before it could rename or remove them) are removed: no kill leaves litter
/// for good. A live process's, or one's we may not signal, are not ours to judge.
inline void remove_stale_temporaries(const std::string& target) {
    const std::string dir = folder_of(target), tmp = base_of(target) + ".tmp-", old = base_of(target) + ".old-";
    DIR* d = ::opendir(dir.c_str());
    if (!d) return;
    while (const dirent* e = ::readdir(d)) {
        std::string name = e->d_name;
        std::size_t prefix = name.rfind(tmp, 0) == 0 ? tmp.size() : name.rfind(old, 0) == 0 ? old.size() : 0;
        if (prefix == 0) continue;
        std::string digits = name.substr(prefix);
        if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        const pid_t pid = static_cast<pid_t>(std::stol(digits));
        if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
        ::unlink((dir + "/" + name).c_str());
    }
    ::closedir(d);
}

/// Writes all of `text` to `fd`; `budget` (a test hook, negative: off) fails the write after
/// that many bytes in all.
inline void write_all(int fd, const std::string& text, const std::string& path, long& budget) {
    std::size_t done = 0;
    while (done < text.size()) {
        std::size_t chunk = text.size() - done;
        if (budget >= 0) {
            if (budget == 0) throw FileWriteError(path + ": write failed (injected failure)");
            chunk = std::min<std::size_t>(chunk, static_cast<std::size_t>(budget));
        }
        ssize_t n = ::write(fd, text.data() + done, chunk);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw FileWriteError(path + ": write failed: " + std::strerror(errno));
        }
        done += static_cast<std::size_t>(n);
        if (budget >= 0) budget -= n;
    }
}

}  // namespace atomic_file_detail

/// Writes every file, or none. A regular file (or a new one) is written to a temporary
/// `<name>.tmp-<pid>` in its folder, flushed to disk, and renamed into place only after every
/// file was written in full: a reader never sees a half-written file. A symbolic link is
/// followed and its target replaced (the link stays). A character device or a FIFO
/// (`/dev/null`, `/dev/stdout`, a named pipe) is written through, never replaced; any other
/// kind of file (a folder, a block device, a socket) is refused. On any error every temporary
/// is removed and no regular file has changed. `failure_budget` is a test hook (see write_all).
inline void write_files_atomically(const std::vector<FileText>& files, long failure_budget = -1) {
    using namespace atomic_file_detail;
    struct Plan {
        const FileText* file;
        std::string target, temp;
        bool through = false;
    };
    std::vector<Plan> plans;
    auto cleanup = [&] {
        for (const auto& p : plans)
            if (!p.temp.empty()) ::unlink(p.temp.c_str());
    };
    try {
        for (const auto& f : files) {
            // The kind of what the path names after every link (stat follows /proc's magic
            // links too: /dev/stdout onto a pipe is a FIFO); the links are read only to find
            // the regular file to replace, or the one a dangling link would create.
            Plan p{&f, "", "", false};
            struct stat st;
            if (::stat(f.path.c_str(), &st) == 0) {
                if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
                    p.through = true;
                } else if (S_ISDIR(st.st_mode)) {
                    throw FileWriteError(f.path + ": is a folder, not a file");
                } else if (!S_ISREG(st.st_mode)) {
                    throw FileWriteError(f.path + ": is neither a regular file, a character device nor a FIFO: not replaced");
                }
            } else if (errno != ENOENT) {
                throw FileWriteError(f.path + ": " + std::strerror(errno));
            }
            if (!p.through) p.target = follow_links(f.path);
            plans.push_back(p);
        }
        for (auto& p : plans) {
            if (p.through) continue;
            remove_stale_temporaries(p.target);
            std::string temp = sibling(p.target, ".tmp-");
            int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
            if (fd < 0)
                throw FileWriteError(p.file->path + ": cannot create a file in " + folder_of(p.target) + ": " + std::strerror(errno));
            p.temp = temp;
            try {
                write_all(fd, p.file->text, p.file->path, failure_budget);
                if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0)
                    throw FileWriteError(p.file->path + ": cannot flush: " + std::strerror(errno));
            } catch (...) {
                ::close(fd);
                throw;
            }
            if (::close(fd) != 0) throw FileWriteError(p.file->path + ": cannot close: " + std::strerror(errno));
        }
        // Devices and FIFOs after the temporaries (a failed file stops before them), before
        // the renames: nothing is renamed unless everything was written.
        for (const auto& p : plans) {
            if (!p.through) continue;
            int fd = ::open(p.file->path.c_str(), O_WRONLY | O_CLOEXEC);
            if (fd < 0) throw FileWriteError(p.file->path + ": cannot open: " + std::strerror(errno));
            try {
                write_all(fd, p.file->text, p.file->path, failure_budget);
            } catch (...) {
                ::close(fd);
                throw;
            }
            ::close(fd);
        }
        // Several files (a C header and its source) change together or not at all: each existing
        // target is first kept under a second name (a hard link), so that when a later rename
        // fails the earlier ones are undone.
        std::vector<std::string> kept(plans.size());
        for (std::size_t i = 0; plans.size() > 1 && i < plans.size(); ++i) {
            if (plans[i].through || ::access(plans[i].target.c_str(), F_OK) != 0) continue;
            std::string k = sibling(plans[i].target, ".old-");
            ::unlink(k.c_str());
            if (::link(plans[i].target.c_str(), k.c_str()) == 0) kept[i] = k;
        }
        auto drop_kept = [&] {
            for (auto& k : kept)
                if (!k.empty()) ::unlink(k.c_str());
        };
        std::size_t renamed = 0;
        try {
            for (; renamed < plans.size(); ++renamed) {
                Plan& p = plans[renamed];
                if (p.through) continue;
                if (::rename(p.temp.c_str(), p.target.c_str()) != 0)
                    throw FileWriteError(p.file->path + ": cannot replace: " + std::strerror(errno));
                p.temp.clear();
            }
        } catch (...) {
            for (std::size_t i = 0; i < renamed; ++i) {
                if (plans[i].through) continue;
                if (!kept[i].empty()) ::rename(kept[i].c_str(), plans[i].target.c_str());
                else ::unlink(plans[i].target.c_str());
                kept[i].clear();
            }
            drop_kept();
            throw;
        }
        drop_kept();
    } catch (...) {
        cleanup();
        throw;
    }
}

}  // namespace derive_runtime
