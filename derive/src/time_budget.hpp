// Bounds on symbolic work that GiNaC cannot interrupt: a watchdog for the commands that must
// derive symbolically, and a child process for work that may be given up (generate's "auto").
#pragma once

#include <functional>
#include <optional>
#include <string>

namespace derive {

/// "the symbolic (Lagrangian) derivation of this model passed its time budget of S s [while
/// deriving STAGE] (...): <the way out>": one wording for every place that enforces the budget.
std::string symbolic_budget_message(double seconds, const std::string& stage = "");

/// While alive, ends the process with `message` on stderr and exit status 2 once `seconds`
/// have passed (0: never). Nothing has been written by then: outputs are written after the
/// symbolic work, and disarm() is called before writing.
class Watchdog {
public:
    Watchdog(double seconds, std::string message);
    ~Watchdog();
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;
    void disarm();

private:
    struct State;
    State* state_;
};

/// Runs `work` in a child process and returns its text, or nothing if it fails or takes
/// longer than `seconds` (the child is then killed).
std::optional<std::string> run_in_child(double seconds, const std::function<std::string()>& work);

}  // namespace derive
