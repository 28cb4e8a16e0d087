// Trajectory → CSV text; temp-file-and-rename writing.
#include "derive_runtime/csv.hpp"

#include "derive_runtime/atomic_file.hpp"

#include <charconv>
#include <cstdio>

namespace derive_runtime {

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

void write_file_atomically(const std::string& path, const std::string& text) { write_files_atomically({{path, text}}); }

}  // namespace derive_runtime
