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

struct GridCache {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const hexapod::HeightGrid>> grids;
};

// The grid of `path`, read again when the file changed (by size and
// modification time) since it was last read.
std::shared_ptr<const hexapod::HeightGrid> LoadGrid(const std::string& path,
                                                    const std::string& dataset) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  const auto modified = std::filesystem::last_write_time(path, error);
  if (error) throw io::HeightGridError("cannot be read: " + error.message());
  static GridCache cache;
  const std::lock_guard<std::mutex> lock(cache.mutex);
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

}  // namespace

std::string ReadModelFiles(ExperimentConfig& config, const std::string& experiment_path,
                           const YamlReader& reader) {
  auto* hexapod = std::get_if<HexapodModel>(&config.model);
  if (hexapod == nullptr || !hexapod->ground) return "";
  auto* map = std::get_if<hexapod::HeightMapGroundParams>(&*hexapod->ground);
  if (map == nullptr) return "";
  const std::filesystem::path file(map->file);
  const std::filesystem::path found =
      file.is_absolute() ? file : std::filesystem::path(experiment_path).parent_path() / file;
  map->resolved_file = found.lexically_normal().string();
  try {
    map->grid = LoadGrid(map->resolved_file, map->dataset);
  } catch (const io::HeightGridError& e) {
    throw InputError(reader.Locate("model.ground.file"), "model.ground.file",
                     "height map '" + map->resolved_file + "' " + e.what());
  }
  return "\nheight_map " + Digest(*map->grid);
}

}  // namespace aquasim::config
