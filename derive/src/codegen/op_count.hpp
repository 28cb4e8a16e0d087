// Floating-point operation counts of emitted expressions, as `derive generate --stats` prints.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace derive {

struct OpCount {
    long additions = 0, multiplications = 0, divisions = 0, trig_calls = 0, sqrt_calls = 0, other_calls = 0;

    long total() const { return additions + multiplications + divisions + trig_calls + sqrt_calls + other_calls; }
    OpCount& operator+=(const OpCount& o);
    std::string str() const;
};

/// Counts the operations of `e` as the C++ printer emits it (integer powers as repeated
/// multiplication, rational coefficients as one multiplication, x^-n as one division).
/// Shared subtrees count each time they occur: pass CSE output to count with sharing.
OpCount count_operations(const GiNaC::ex& e);

}  // namespace derive
