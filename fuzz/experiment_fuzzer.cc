// libFuzzer target for the experiment loader and sweep expansion: any bytes
// must either load or fail with an InputError (a located message), never
// crash, hang or trip a sanitizer. Built by `make fuzz` (clang), seeded
// from experiments/ and the bad-input corpus, with the YAML dictionary
// fuzz/yaml.dict (anchors, aliases, tags).
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/errors.h"
#include "config/experiment_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aquasim::config::Experiment experiment =
        aquasim::config::Experiment::LoadText(text, "fuzz.yaml");
    // Expanding every run again exercises the patch path the workers use.
    for (std::uint64_t i = 0; i < experiment.RunCount() && i < 16; ++i) experiment.LoadRun(i);
  } catch (const aquasim::InputError&) {
    // Bad input, reported: fine.
  } catch (const aquasim::UnreadableInput&) {
    // An extends base that does not exist or cannot be read, reported: fine.
  }
  return 0;
}
