// URDF → tree-form model file (urdfdom). Being written: until then every URDF is refused.
#include "urdf_import.hpp"

#include <algorithm>
#include <cctype>

#include "diagnostics.hpp"

namespace derive {

bool is_urdf_path(const std::string& path) {
    if (path.size() < 5) return false;
    std::string ext = path.substr(path.size() - 5);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".urdf";
}

UrdfImport import_urdf_file(const std::string& path, const std::string&) {
    throw InputError({path, 0, 0}, "URDF input is not available yet");
}

}  // namespace derive
