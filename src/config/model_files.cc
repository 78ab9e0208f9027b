// The files a model reads (see model_files.h).
#include "config/model_files.h"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <variant>

#include "common/errors.h"
#include "common/hash.h"
#include "io/height_grid_file.h"

namespace aquasim::config {
namespace {

namespace fs = std::filesystem;

struct GridCache {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const hexapod::HeightGrid>> grids;
};

// The grid of `path`, read again when the file changed (by size and
// modification time) since it was last read.
std::shared_ptr<const hexapod::HeightGrid> LoadGrid(const std::string& path,
                                                    const std::string& dataset) {
  std::error_code error;
  const auto size = fs::file_size(path, error);
  const auto modified = fs::last_write_time(path, error);
  static GridCache cache;
  const std::lock_guard<std::mutex> lock(cache.mutex);
  if (error) return std::make_shared<const hexapod::HeightGrid>(io::ReadHeightGrid(path, dataset));
  auto& grid = cache.grids[path + "\n" + dataset + "\n" + std::to_string(size) + "\n" +
                           std::to_string(modified.time_since_epoch().count())];
  if (!grid) grid = std::make_shared<const hexapod::HeightGrid>(io::ReadHeightGrid(path, dataset));
  return grid;
}

std::string Digest(const hexapod::HeightGrid& grid) {
  Fnv1a64Stream hash;
  hash.Add(&grid.rows, sizeof grid.rows);
  hash.Add(&grid.columns, sizeof grid.columns);
  hash.Add(grid.heights.data(), grid.heights.size() * sizeof(double));
  return HexId(hash.value());
}

// The folder a relative path at `key` is resolved from: that of the file
// the key was written in, or the experiment file's (a --set, a default).
fs::path FolderOf(const std::string& key, const std::string& experiment_path,
                  const YamlReader& reader) {
  const SourceLocation where = reader.Locate(key);
  const std::string& file = where.line > 0 ? where.file : experiment_path;
  return fs::path(file).parent_path();
}

}  // namespace

namespace {

// Finds and reads one file a model's parameters name (see ReadModelFiles).
ModelFile ReadModelFile(const hexapod::ModelFileField& field, const std::string& experiment_path,
                        const YamlReader& reader) {
  const std::string key = "model." + field.key;
  const fs::path file(*field.file);
  if (!file.is_absolute()) {
    const fs::path top = fs::path(experiment_path).parent_path();
    const fs::path found = (FolderOf(key, experiment_path, reader) / file).lexically_normal();
    *field.resolved_file = found.string();
    const fs::path from_top = top.empty() ? found : found.lexically_relative(top);
    if (!from_top.empty()) *field.file = from_top.string();
  } else {
    *field.resolved_file = file.lexically_normal().string();
  }
  try {
    *field.grid = LoadGrid(*field.resolved_file, *field.dataset);
  } catch (const io::HeightGridError& e) {
    throw InputError(reader.Locate(key), key,
                     "height map '" + *field.resolved_file + "' " + e.what());
  }
  return ModelFile{key, *field.file, *field.resolved_file, Digest(**field.grid)};
}

}  // namespace

std::vector<ModelFile> ReadModelFiles(ExperimentConfig& config, const std::string& experiment_path,
                                      const YamlReader& reader) {
  // Whatever the model, the files its parameters say they name.
  const std::vector<hexapod::ModelFileField> fields = std::visit(
      [](auto& model) -> std::vector<hexapod::ModelFileField> {
        if constexpr (requires { model.Files(); }) {
          return model.Files();
        } else {
          return {};
        }
      },
      config.model);
  std::vector<ModelFile> files;
  for (const hexapod::ModelFileField& field : fields) {
    files.push_back(ReadModelFile(field, experiment_path, reader));
  }
  return files;
}

std::string ModelFilesIdText(const std::vector<ModelFile>& files) {
  std::string text;
  for (const ModelFile& file : files) text += "\nheight_map " + file.digest;
  return text;
}

}  // namespace aquasim::config
