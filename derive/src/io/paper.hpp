// A paper's printed equations, transcribed as written, read against a model's quantities.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace derive {

/// One printed equation: "quantity = printed" (or "printed = equals" for an equation of
/// motion, whose quantity is then eom_<coordinate>).
struct PaperEquation {
    std::string number;          // the paper's equation number, e.g. "24"
    std::string quantity;        // what it claims to be, e.g. "v2_pendulum" or "vx_pendulum^2"
    std::string printed_text;    // as transcribed, for reports
    SourcePos pos;
    GiNaC::matrix derived;       // the quantity, from the derivation
    GiNaC::matrix printed;       // the transcription minus its right side, notation resolved
    std::vector<std::string> notation_used;  // "I_o as I0" when the transcription used an alias
    std::string note;
};

/// A numbered equation the file lists but that states no derived quantity.
struct PaperSkipped {
    std::string number, reason;
};

struct Paper {
    std::string file, title, citation;
    std::vector<PaperEquation> equations;
    std::vector<PaperSkipped> not_checked;
};

/// Reads a paper transcription. Printed expressions may use the model's symbols (q, dq, ddq,
/// parameters, inputs), the names of derived quantities (see named_quantities), and aliases
/// from the file's [notation] table, which records how the paper spells a model symbol.
Paper load_paper_file(const std::string& path, const Model& model,
                      const std::map<std::string, GiNaC::matrix>& quantities);

Paper load_paper_text(const std::string& text, const std::string& display_path, const Model& model,
                      const std::map<std::string, GiNaC::matrix>& quantities);

}  // namespace derive
