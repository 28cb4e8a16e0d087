// Helpers shared by the tests: paths into the source tree, running the CLI.
#pragma once

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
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
