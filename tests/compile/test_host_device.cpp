// DERIVE_HOST_DEVICE: under nvcc (__CUDACC__) every function of a generated C++ header
// is __host__ __device__; elsewhere the macro is empty; a user's own definition wins. nvcc is not
// on these machines, so the preprocessor shows what it would see, with stand-ins for its keywords.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "test_support.hpp"

using namespace test_support;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
    return n;
}

// The model's namespace as the compiler sees it with these definitions (comments removed, and
// <cmath> before it left out).
std::string preprocessed(const std::string& header, const std::string& definitions) {
    RunResult r = run("g++ -std=c++17 -E -P -x c++ " + definitions + " '" + header + "'", " 2>/dev/null");
    REQUIRE(r.status == 0);
    std::string stem = header.substr(header.rfind('/') + 1);
    std::size_t at = r.out.find("namespace " + stem.substr(0, stem.size() - 4) + " {");
    REQUIRE(at != std::string::npos);
    return r.out.substr(at);
}

std::vector<std::string> headers() {
    return {source_path("generated/furuta_paper.hpp"), source_path("generated/furuta_full.hpp"), source_path("generated/furuta_tree.hpp"),
            source_path("generated/rotary_double_pendulum.hpp"),
            std::string(DERIVE_C_EMITTER_GENERATED) + "/chain_spatial_12.hpp"};  // the loop form: helpers in namespace detail
}

}  // namespace

TEST_CASE("every generated function is __host__ __device__ under nvcc, plain C++17 elsewhere") {
    for (const auto& h : headers()) {
        INFO(h);
        const std::string source = read_file(h);
        // Every definition of a function ends its first line with "noexcept {"; the header has
        // no other inline entities.
        const std::size_t functions = count(source, "noexcept {");
        CHECK(functions >= 10);  // parameter() and the nine of the API, at least
        CHECK(count(source, "DERIVE_HOST_DEVICE inline ") == functions);

        std::string cuda = preprocessed(h, "-D__CUDACC__ -D__host__=STANDIN_HOST -D__device__=STANDIN_DEVICE");
        CHECK(count(cuda, "STANDIN_HOST STANDIN_DEVICE inline ") == functions);
        CHECK(count(cuda, "inline ") == functions);  // none without the qualifiers

        std::string plain = preprocessed(h, "");
        CHECK(count(plain, "inline ") == functions);
        CHECK(count(plain, "__host__") == 0);
        CHECK(count(plain, "__device__") == 0);
        CHECK(count(plain, "DERIVE_HOST_DEVICE") == 0);

        std::string own = preprocessed(h, "-D__CUDACC__ -DDERIVE_HOST_DEVICE=STANDIN_OWN");
        CHECK(count(own, "STANDIN_OWN inline ") == functions);
        CHECK(count(own, "__host__") == 0);
    }
}
