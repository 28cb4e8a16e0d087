// `derive import`: URDF → model file, with the name mapping on stdout and warnings on stderr.
#include <cstdio>
#include <iostream>

#include "base/output_files.hpp"
#include "cli/commands.hpp"
#include "io/model_file.hpp"
#include "io/model_file_writer.hpp"
#include "io/urdf_import.hpp"

namespace derive {

int run_import(const CommonOptions&, const ImportOptions& options) {
    UrdfImport imported = import_urdf_file(options.urdf, options.name);
    for (const Diagnostic& w : imported.diagnostics) std::cerr << w.str() << "\n";
    const std::string text = write_model_file(imported.robot);
    // The model reader accepts what is written (the importer and the model builder check
    // everything the reader checks, at the URDF's lines and columns): read it once more, so
    // that no invalid file is ever written.
    load_model_text(text, options.output);
    write_files_atomically({{options.output, text}});
    std::printf("%s: model %s, %zu coordinates, %zu bodies, %zu parameters\n", options.output.c_str(), imported.model_name.c_str(),
                imported.coordinates, imported.bodies, imported.parameters);
    std::printf("names (URDF -> model file):\n");
    for (const UrdfName& n : imported.names) {
        if (n.kind == "robot")
            std::printf("  robot %s -> namespace %s\n", n.from.c_str(), n.to.c_str());
        else if (n.kind == "joint")
            std::printf("  joint %s -> coordinate %s, input tau_%s\n", n.from.c_str(), n.to.c_str(), n.to.c_str());
        else if (n.to == "world")
            std::printf("  link %s -> the world frame (root, welded)\n", n.from.c_str());
        else
            std::printf("  link %s -> body %s\n", n.from.c_str(), n.to.c_str());
    }
    return exit_ok;
}

}  // namespace derive
