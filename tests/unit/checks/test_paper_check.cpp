// The paper diff on the real transcription, and on deliberately wrong copies of it.
#include <doctest/doctest.h>

#include <algorithm>

#include "io/load_model.hpp"
#include "io/model_file.hpp"
#include "base/json.hpp"
#include "checks/paper_diff.hpp"
#include "report/check_report.hpp"
#include "test_support.hpp"

using namespace derive;
using test_support::read_file;
using test_support::source_path;

namespace {

struct Checked {
    Model model;
    Mechanics mech;
    PaperDiff diff;
};

Checked check_text(const std::string& paper_text) {
    Checked c{load_model_file(source_path("derive/models/furuta_paper.toml")), {}, {}};
    c.mech = derive_mechanics(c.model);
    Paper paper = load_paper_text(paper_text, "paper.toml", c.model, named_quantities(c.model, c.mech));
    c.diff = diff_against_paper(c.model, c.mech, paper);
    return c;
}

std::string transcription() { return read_file(source_path("derive/papers/furuta_paper_equations.toml")); }

std::map<std::string, std::string> statuses(const PaperDiff& diff) {
    std::map<std::string, std::string> s;
    for (const auto& e : diff.equations) s[e.number + " " + e.quantity] = to_string(e.status);
    return s;
}

}  // namespace

TEST_CASE("the real transcription: what the check finds in the paper") {
    Checked c = check_text(transcription());
    auto s = statuses(c.diff);
    // Every numbered equation from (5) to (35) is either checked or listed as not checked.
    std::set<std::string> numbers;
    for (const auto& e : c.diff.equations) numbers.insert(e.number);
    for (const auto& n : c.diff.not_checked) numbers.insert(n.number);
    for (int n = 5; n <= 35; ++n) {
        INFO("equation ", n);
        CHECK(numbers.count(std::to_string(n)));
    }

    // (21): the cross term of the squared x velocity is printed with the wrong sign.
    CHECK(s.at("21 vx_pendulum^2") == "differs");
    // (24), carried into (27): a stray m1 in the cross term of V².
    CHECK(s.at("24 v2_pendulum") == "differs");
    CHECK(s.at("27 K") == "differs");
    // (35): the printed C is not the Christoffel one but gives the same C q̇.
    CHECK(s.at("35 C") == "equivalent");
    std::size_t differs = 0, equivalent = 0;
    for (const auto& [key, status] : s) {
        differs += status == "differs";
        equivalent += status == "equivalent";
    }
    CHECK(differs == 3);
    CHECK(equivalent == 1);
    CHECK(c.diff.any_differs());

    for (const auto& e : c.diff.equations) {
        if (e.number == "24") {
            REQUIRE(e.terms.only_in_a.size() == 1);
            REQUIRE(e.terms.only_in_b.size() == 1);
            CHECK(e.terms.only_in_a[0].find("m1") != std::string::npos);
            CHECK(e.terms.only_in_b[0].find("m1") == std::string::npos);
        }
        if (e.number == "35" && e.quantity == "C") CHECK(e.detail.find("breaks the skew-symmetry") != std::string::npos);
        if (e.number == "35" && e.quantity == "M") CHECK(e.notation_used == std::vector<std::string>{"I_o as I0"});
    }
}

TEST_CASE("a mis-transcribed copy differs at exactly that equation") {
    std::string text = transcription();
    // Drop the square of l1 in M[1,1] of (35).
    std::string printed = "\"I1 + m1*l1^2\"";
    REQUIRE(text.find(printed) != std::string::npos);
    text.replace(text.find(printed), printed.size(), "\"I1 + m1*l1\"");
    Checked wrong = check_text(text);
    Checked right = check_text(transcription());
    auto a = statuses(wrong.diff), b = statuses(right.diff);
    for (const auto& [key, status] : a) {
        INFO(key);
        if (key == "35 M") {
            CHECK(status == "differs");
        } else {
            CHECK(status == b.at(key));
        }
    }
    for (const auto& e : wrong.diff.equations)
        if (e.number == "35" && e.quantity == "M") {
            CHECK(e.terms.only_in_a == std::vector<std::string>{"[1,1] l1*m1"});
            CHECK(e.terms.only_in_b == std::vector<std::string>{"[1,1] l1^2*m1"});
        }
}

TEST_CASE("a corrected (24) matches, so the check is not simply negative about it") {
    std::string text = transcription();
    std::string printed = "2*L0*l1*m1*dtheta0*dtheta1*cos(theta1)\"\n\n[[equation]]\nnumber = \"25\"";
    REQUIRE(text.find(printed) != std::string::npos);
    text.replace(text.find(printed), printed.size(), "2*L0*l1*dtheta0*dtheta1*cos(theta1)\"\n\n[[equation]]\nnumber = \"25\"");
    for (const auto& e : check_text(text).diff.equations)
        if (e.number == "24") CHECK(to_string(e.status) == std::string("match"));
}

TEST_CASE("JSON output has the documented shape") {
    Checked c = check_text(transcription());
    std::string json = check_report_json(c.diff);
    CHECK(json.rfind("{\"model\": \"furuta_paper\", \"paper\": \"paper.toml\", \"equations\": [", 0) == 0);
    CHECK(json.find("{\"number\": \"24\", \"quantity\": \"v2_pendulum\", \"status\": \"differs\", \"difference\": ") !=
          std::string::npos);
    CHECK(json.find("\"only_in_paper\": [\"2*") != std::string::npos);
    CHECK(json_string("a\"b\\c\n") == "\"a\\\"b\\\\c\\n\"");
}

TEST_CASE("a transcription that declares another model is refused at its 'model' key") {
    // Checked against the wrong model every difference would be blamed on the paper, and check's
    // exit status is read by scripts: refused, not warned about.
    std::string text = transcription();
    const std::string key = "model = \"furuta_paper\"";
    std::size_t at = text.find(key);
    REQUIRE(at != std::string::npos);
    text.replace(at, key.size(), "model = \"some_other_robot\"");
    int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    try {
        check_text(text);
        FAIL("accepted");
    } catch (const InputError& e) {
        CHECK(e.pos().line == line);
        CHECK(e.pos().column == 9);
        CHECK(e.reason().find("this transcription is of model 'some_other_robot', not of 'furuta_paper'") == 0);
    }
}

TEST_CASE("an error inside a multi-line or escaped paper string is reported where it is in the file") {
    std::string text = transcription();
    std::string bad = "\n[[equation]]\nnumber = \"99\"\nquantity = \"K\"\nprinted = \"\"\"\n  theta0 +\n    nosuch\"\"\"\n";
    int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
    try {
        check_text(text + bad);
        FAIL("accepted");
    } catch (const InputError& e) {
        CHECK(e.pos().line == lines + 6);  // the line of 'nosuch', not of the opening quotes
        CHECK(e.pos().column == 5);
        CHECK(e.reason() == "unknown symbol 'nosuch' in expression \"theta0 + nosuch\"");
    }
}
