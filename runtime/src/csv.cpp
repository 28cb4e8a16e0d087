// Trajectory → CSV text; temp-file-and-rename writing.
#include "derive_runtime/csv.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace derive_runtime {

std::string trajectory_csv(const ModelInfo& info, const Trajectory& trajectory) {
    std::string out = "t";
    for (const auto& c : info.coordinates) out += "," + c;
    for (const auto& c : info.coordinates) out += ",d" + c;
    for (const auto& u : info.inputs) out += "," + u;
    out += "\n";
    char buf[32];
    for (std::size_t k = 0; k < trajectory.t.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.17g", trajectory.t[k]);
        out += buf;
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
