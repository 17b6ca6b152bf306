// libFuzzer harness: any text as a sweep file. The parser may refuse it (an
// InputError naming the place and what is wrong), never crash, hang or throw
// anything else. It reads no other file: paths are only joined, not opened.
#include <cstddef>
#include <cstdint>
#include <string>

#include "errors.hpp"
#include "sweep/sweep_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        swell::parse_sweep("fuzz_sweep.json", text);
    } catch (const swell::InputError&) {
        // a clear refusal is the expected answer to bad input
    }
    return 0;
}
