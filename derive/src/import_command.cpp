// `derive import`: URDF → model file.
#include "commands.hpp"
#include "urdf_import.hpp"

namespace derive {

int run_import(const CommonOptions&, const ImportOptions& options) {
    import_urdf_file(options.urdf, options.name);
    return exit_ok;
}

}  // namespace derive
