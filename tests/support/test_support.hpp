// Helpers shared by the tests: paths into the source tree, running the CLI.
#pragma once

#include <dirent.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

namespace test_support {

inline std::string source_path(const std::string& relative) { return std::string(DERIVE_SOURCE_DIR) + "/" + relative; }

inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The names in folder `dir` (dot files left out), sorted; empty when it cannot be read.
inline std::vector<std::string> files_in(const std::string& dir) {
    std::vector<std::string> out;
    if (DIR* d = ::opendir(dir.c_str())) {
        while (dirent* e = ::readdir(d))
            if (e->d_name[0] != '.') out.emplace_back(e->d_name);
        ::closedir(d);
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// The names in `dir` that end in `suffix` (".toml"), sorted.
inline std::vector<std::string> files_in(const std::string& dir, const std::string& suffix) {
    std::vector<std::string> out;
    for (std::string& name : files_in(dir))
        if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
            out.push_back(std::move(name));
    return out;
}

inline void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

struct RunResult {
    int status = -1;
    std::string out;  // stdout and stderr, interleaved
};

/// Runs a shell command, capturing stdout and stderr (or, with `redirect` empty, only what
/// the command's own redirections send to stdout).
inline RunResult run(const std::string& command, const std::string& redirect = " 2>&1") {
    RunResult r;
    FILE* pipe = ::popen((command + redirect).c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
    int raw = ::pclose(pipe);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    return r;
}

inline std::string derive_binary() { return DERIVE_BINARY; }

/// A fresh empty folder under the build's temporary area.
inline std::string temp_folder(const std::string& name) {
    std::string dir = "/tmp/derive-test-" + name + "-" + std::to_string(::getpid());
    run("rm -rf '" + dir + "' && mkdir -p '" + dir + "'");
    return dir;
}

}  // namespace test_support
