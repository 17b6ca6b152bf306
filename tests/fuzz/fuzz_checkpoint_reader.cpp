// libFuzzer harness: any bytes as a checkpoint file. The reader refuses what
// is not an intact checkpoint of its format (InputError), never crashes or
// allocates without bound (sizes are checked against the file's length).
#include <cstddef>
#include <cstdint>
#include <string>

#include "errors.hpp"
#include "simulation/checkpoint_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        swell::parse_checkpoint(bytes, "fuzz.checkpoint");
    } catch (const swell::InputError&) {
    }
    return 0;
}
