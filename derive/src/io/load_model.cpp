// Dispatch on the file's format, and positions of an imported URDF mapped back into it.
#include "io/load_model.hpp"

#include "base/input_file.hpp"
#include "io/model_file.hpp"
#include "io/urdf_import.hpp"

namespace derive {

LoadedModel load_model(const std::string& path) {
    if (!is_urdf_path(path)) return {load_model_text(read_input_file(path, max_model_file_bytes), path), {}};
    UrdfImport imported = import_urdf_file(path);
    // Positions in the imported text become the URDF lines they came from.
    auto at = [&](const SourcePos& pos) { return SourcePos{path, imported.urdf_line(pos.line), 0}; };
    try {
        Model m = load_model_text(imported.model_toml, path);
        for (auto& c : m.coordinates) c.pos = at(c.pos);
        for (auto& p : m.parameters) p.pos = at(p.pos);
        for (auto& b : m.bodies) {
            b.pos = at(b.pos);
            b.joint.pos = at(b.joint.pos);
        }
        return {std::move(m), std::move(imported.diagnostics)};
    } catch (const InputError& e) {
        throw InputError(at(e.pos()), e.reason());
    }
}

Model load_model_file(const std::string& path) { return load_model(path).model; }

}  // namespace derive
