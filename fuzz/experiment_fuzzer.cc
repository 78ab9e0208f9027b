// libFuzzer target for the experiment loader and sweep expansion: any bytes
// must either load or fail with an InputError (a located message), never
// crash, hang or trip a sanitizer. Built by `make fuzz` (clang), seeded
// from experiments/, the bad-input corpus and fuzz/seeds/, with the YAML
// dictionary fuzz/yaml.dict (anchors, aliases, tags, height maps).
//
// Two things a 4 KiB input cannot hold are made for it:
// - model files: before the first input, fuzz_maps/ next to the working
//   directory gets height maps a `file:` can name (a good CSV, a CSV with a
//   bad field, an empty one, a FIFO, an HDF5 grid that declares 200000 x
//   200000 heights and one whose dimensions' product wraps);
// - large documents: an input "#x<N>\n<head>\0<unit>\0<tail>" is loaded as
//   head + N copies of unit + tail (N at most 150000), so that flow lists
//   of hundreds of thousands of scalars meet the loader's node limit.
#include <hdf5.h>
#include <sys/stat.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "config/experiment_loader.h"

namespace {

constexpr long kMaxRepeats = 150000;

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// An HDF5 file with an unallocated dataset "height" of `rows` x `columns`.
void WriteDeclaredGrid(const std::string& path, hsize_t rows, hsize_t columns) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t dims[2] = {rows, columns};
  const hsize_t chunk[2] = {1, 1};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, 2, chunk);
  const hid_t dataset =
      H5Dcreate2(file, "height", H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  H5Dclose(dataset);
  H5Pclose(plist);
  H5Sclose(space);
  H5Fclose(file);
}

// The document an input stands for (see the header).
std::string Document(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.rfind("#x", 0) != 0) return text;
  const std::size_t line_end = text.find('\n');
  const std::size_t first_cut = text.find('\0');
  const std::size_t second_cut =
      first_cut == std::string::npos ? std::string::npos : text.find('\0', first_cut + 1);
  if (line_end == std::string::npos || second_cut == std::string::npos || first_cut < line_end) {
    return text;
  }
  const long repeats = std::strtol(text.c_str() + 2, nullptr, 10);
  if (repeats < 0 || repeats > kMaxRepeats) return text;
  const std::string head = text.substr(line_end + 1, first_cut - line_end - 1);
  const std::string unit = text.substr(first_cut + 1, second_cut - first_cut - 1);
  std::string document = head;
  for (long k = 0; k < repeats; ++k) document += unit;
  return document + text.substr(second_cut + 1);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::mkdir("fuzz_maps", 0755);
  WriteFile("fuzz_maps/flat.csv", "0, 0, 0\n0, 0, 0\n0, 0, 0\n");
  WriteFile("fuzz_maps/bad.csv", "0, 0\n0, x\n");
  WriteFile("fuzz_maps/empty.csv", "# no heights\n");
  ::mkfifo("fuzz_maps/fifo.csv", 0644);
  WriteDeclaredGrid("fuzz_maps/huge.h5", 200000, 200000);
  WriteDeclaredGrid("fuzz_maps/wrap.h5", (hsize_t{1} << 32) + 1, hsize_t{1} << 32);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = Document(data, size);
  try {
    const aquasim::config::Experiment experiment =
        aquasim::config::Experiment::LoadText(text, "fuzz.yaml");
    // Expanding every run again exercises the patch path the workers use.
    for (std::uint64_t i = 0; i < experiment.RunCount() && i < 16; ++i) experiment.LoadRun(i);
  } catch (const aquasim::InputError&) {
    // Bad input, reported: fine.
  } catch (const aquasim::UnreadableInput&) {
    // An extends base or a model file that does not exist or cannot be read, reported: fine.
  }
  return 0;
}
