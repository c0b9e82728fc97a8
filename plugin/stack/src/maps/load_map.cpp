#include "formation/maps/load_map.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <stb_image.h>

#include "formation/config/detail/yaml_reader.h"

namespace formation {
namespace {

using namespace yaml_reader;

// A decoded grey image; row 0 is the image's top row.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
  std::uint8_t at(int column, int row) const {
    return pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(column)];
  }
};

// The bytes of pixel data a binary PNM (P5 grey, P6 colour) header promises, and where that
// data starts; nullopt for any other file or a header that does not parse. Netpbm's
// header: the magic, then width, height and maxval, each after whitespace or '#' comments,
// then a single whitespace byte.
struct PnmLayout {
  std::uintmax_t data_offset_bytes = 0;
  std::uintmax_t data_bytes = 0;
};
std::optional<PnmLayout> read_pnm_layout(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {0, 0};
  if (!in.read(magic, 2) || magic[0] != 'P' || (magic[1] != '5' && magic[1] != '6')) return std::nullopt;
  std::uintmax_t fields[3] = {0, 0, 0};  // width, height, maxval
  for (std::uintmax_t& field : fields) {
    int c = in.get();
    while (c == '#' || std::isspace(c)) {
      if (c == '#') {
        while (c != '\n' && c != std::char_traits<char>::eof()) c = in.get();
      }
      c = in.get();
    }
    if (!std::isdigit(c)) return std::nullopt;
    for (; std::isdigit(c); c = in.get()) {
      // Saturates past any map's size, so that the byte count below cannot overflow.
      field = std::min<std::uintmax_t>(10 * field + static_cast<std::uintmax_t>(c - '0'), kMaxMapCells + 1);
    }
    if (!std::isspace(c)) return std::nullopt;
  }
  const std::streamoff offset = in.tellg();
  if (offset < 0) return std::nullopt;
  const std::uintmax_t channels = magic[1] == '5' ? 1 : 3;
  const std::uintmax_t bytes_per_sample = fields[2] > 255 ? 2 : 1;
  return PnmLayout{static_cast<std::uintmax_t>(offset), fields[0] * fields[1] * channels * bytes_per_sample};
}

// Decodes a PNG or binary PGM to one grey channel; `source` and `key` name the input in
// errors.
GreyImage decode_image(const std::string& path, const std::string& source, const std::string& key) {
  if (!std::filesystem::is_regular_file(path)) throw ConfigError(source, key, "image '" + path + "' does not exist");
  int width = 0, height = 0, channels = 0;
  // A binary PNM whose header Netpbm's rules do not read is refused before the decoder,
  // which reads such headers its own way and then reads past the file's end.
  {
    std::ifstream in(path, std::ios::binary);
    char magic[2] = {0, 0};
    const bool pnm = in.read(magic, 2) && magic[0] == 'P' && (magic[1] == '5' || magic[1] == '6');
    if (pnm && !read_pnm_layout(path)) {
      throw ConfigError(source, key,
                        "image '" + path + "' has a binary PNM header that does not parse (magic, width, height and "
                                           "maxval, each followed by whitespace)");
    }
  }
  // The header alone first: the decoder allocates whatever size it claims, and it takes a
  // binary PNM that stops short, leaving the missing pixels undefined.
  if (stbi_info(path.c_str(), &width, &height, &channels) == 1) {
    if (static_cast<long long>(width) * static_cast<long long>(height) > kMaxMapCells) {
      throw ConfigError(source, key,
                        "image '" + path + "' is " + std::to_string(width) + " x " + std::to_string(height) +
                            " pixels, more than the " + std::to_string(kMaxMapCells) + " a map may have");
    }
    if (const std::optional<PnmLayout> pnm = read_pnm_layout(path)) {
      const std::uintmax_t file_bytes = std::filesystem::file_size(path);
      if (file_bytes < pnm->data_offset_bytes + pnm->data_bytes) {
        throw ConfigError(source, key,
                          "image '" + path + "' is truncated: its header promises " + std::to_string(pnm->data_bytes) +
                              " bytes of pixels, the file holds " +
                              std::to_string(file_bytes - std::min(file_bytes, pnm->data_offset_bytes)));
      }
    }
  }
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &width, &height, &channels, 1),
                                                 stbi_image_free);
  if (!data) {
    throw ConfigError(source, key,
                      "image '" + path + "' cannot be decoded (" + stbi_failure_reason() +
                          "); PNG and binary PGM are supported");
  }
  if (width <= 0 || height <= 0) throw ConfigError(source, key, "image '" + path + "' is empty");
  GreyImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(data.get(), data.get() + static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  return image;
}

}  // namespace

OccupancyGrid OccupancyMap::to_occupancy_grid() const {
  OccupancyGrid grid(geometry);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] == CellOccupancy::kOccupied) grid.set_occupied(geometry.from_linear(i), true);
  }
  return grid;
}

OccupancyMap load_map_server_yaml(const std::string& yaml_path) {
  const YAML::Node root = load_yaml_map(yaml_path);
  const Context ctx(yaml_path);
  MapReader r(ctx, root, "");

  const YAML::Node image_node = r.child("image");
  if (!image_node.IsDefined()) ctx.fail(root, "image", "missing (the map's PGM or PNG file)");
  std::filesystem::path image_path = read_string(ctx, image_node, "image");
  if (image_path.is_relative()) image_path = std::filesystem::path(yaml_path).parent_path() / image_path;

  if (!r.has("resolution")) ctx.fail(root, "resolution", "missing (metres per pixel)");
  const double resolution = r.real("resolution", 0.0, positive());

  const YAML::Node origin = r.child("origin");
  if (!origin.IsDefined()) ctx.fail(root, "origin", "missing ([x, y, yaw] of the lower-left pixel)");
  if (!origin.IsSequence() || origin.size() != 3) {
    ctx.fail(origin, "origin", "expected [x, y, yaw], got " + describe(origin));
  }
  const Eigen::Vector2d origin_m(read_real(ctx, origin[0], "origin[0]"), read_real(ctx, origin[1], "origin[1]"));
  const double yaw = read_real(ctx, origin[2], "origin[2]");
  if (yaw != 0.0) ctx.fail(origin[2], "origin[2]", "rotated maps are not supported; yaw must be 0, got " + origin[2].Scalar());

  const int negate = r.integer("negate", 0, 0);
  if (negate > 1) ctx.fail(root["negate"], "negate", "must be 0 or 1, got " + std::to_string(negate));
  const double occupied_thresh = r.real("occupied_thresh", 0.65, between(0.0, 1.0));
  const double free_thresh = r.real("free_thresh", 0.196, between(0.0, 1.0));
  if (free_thresh >= occupied_thresh) {
    ctx.fail(root["free_thresh"].IsDefined() ? root["free_thresh"] : root, "free_thresh",
             "must be below occupied_thresh (" + std::to_string(occupied_thresh) + ")");
  }
  const YAML::Node mode = r.child("mode");
  if (mode.IsDefined() && read_string(ctx, mode, "mode") != "trinary") {
    ctx.fail(mode, "mode", "only 'trinary' is supported, got '" + mode.Scalar() + "'");
  }
  r.finish();

  const GreyImage image = decode_image(image_path.string(), yaml_path, "image");
  OccupancyMap map;
  map.source = yaml_path;
  map.image_path = image_path.string();
  map.geometry.origin_world_m = origin_m;
  map.geometry.resolution_m = resolution;
  map.geometry.width = image.width;
  map.geometry.height = image.height;
  map.cells.resize(map.geometry.cell_count());
  for (int row = 0; row < image.height; ++row) {
    for (int column = 0; column < image.width; ++column) {
      const double v = image.at(column, row);
      const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
      const CellOccupancy occupancy = p > occupied_thresh ? CellOccupancy::kOccupied
                                      : p < free_thresh   ? CellOccupancy::kFree
                                                          : CellOccupancy::kUnknown;
      map.cells[map.geometry.linear({column, image.height - 1 - row})] = occupancy;
    }
  }
  return map;
}

OccupancyMap load_stage_bitmap(const std::string& image_path, const Eigen::Vector2d& size_m,
                               const Eigen::Vector2d& centre_world_m) {
  if (!(size_m.x() > 0.0 && size_m.y() > 0.0 && size_m.allFinite())) {
    std::ostringstream value;
    value << "[" << size_m.x() << ", " << size_m.y() << "]";
    throw ConfigError(image_path, "size", "must be positive, got " + value.str());
  }
  const GreyImage image = decode_image(image_path, image_path, "image");
  // Stage stretches the image to the model's size; the cells keep the image's pixels, and
  // a non-square stretch takes the finer of the two scales for square cells.
  const double resolution = std::min(size_m.x() / image.width, size_m.y() / image.height);
  const double cell_count = std::round(size_m.x() / resolution) * std::round(size_m.y() / resolution);
  if (!(cell_count <= static_cast<double>(kMaxMapCells))) {
    std::ostringstream value;
    value << "[" << size_m.x() << ", " << size_m.y() << "]";
    throw ConfigError(image_path, "size",
                      value.str() + " stretches the " + std::to_string(image.width) + " x " +
                          std::to_string(image.height) + " pixel image to more than the " +
                          std::to_string(kMaxMapCells) + " cells a map may have");
  }
  OccupancyMap map;
  map.source = image_path;
  map.image_path = image_path;
  map.geometry.resolution_m = resolution;
  map.geometry.width = static_cast<int>(std::lround(size_m.x() / resolution));
  map.geometry.height = static_cast<int>(std::lround(size_m.y() / resolution));
  map.geometry.origin_world_m = centre_world_m - 0.5 * Eigen::Vector2d(map.geometry.width, map.geometry.height) * resolution;
  map.cells.assign(map.geometry.cell_count(), CellOccupancy::kFree);
  for (int y = 0; y < map.geometry.height; ++y) {
    for (int x = 0; x < map.geometry.width; ++x) {
      // Nearest pixel of the stretched image; image rows run downwards.
      const int column = std::min(image.width - 1, static_cast<int>((x + 0.5) * image.width / map.geometry.width));
      const int row = std::min(image.height - 1,
                               static_cast<int>((map.geometry.height - 1 - y + 0.5) * image.height / map.geometry.height));
      if (image.at(column, row) < 128) map.cells[map.geometry.linear({x, y})] = CellOccupancy::kOccupied;
    }
  }
  return map;
}

}  // namespace formation
