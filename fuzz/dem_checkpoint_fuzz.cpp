// libFuzzer target: fuzz::dem_checkpoint (fuzz/harness.hpp). Built and run by scripts/fuzz.sh.
#include "harness.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    asperity::fuzz::dem_checkpoint({reinterpret_cast<const char*>(data), size});
    return 0;
}
