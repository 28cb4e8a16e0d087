// Dispatch on the file's format: a model file is read, a URDF robot is described and built.
#include "io/load_model.hpp"

#include "base/input_file.hpp"
#include "io/model_file.hpp"
#include "io/robot_model.hpp"
#include "io/urdf_import.hpp"

namespace derive {

LoadedModel load_model(const std::string& path) {
    if (!is_urdf_path(path)) return {load_model_text(read_input_file(path, max_model_file_bytes), path), {}};
    UrdfImport imported = import_urdf_file(path);
    return {build_model(imported.robot), std::move(imported.diagnostics)};
}

Model load_model_file(const std::string& path) { return load_model(path).model; }

}  // namespace derive
