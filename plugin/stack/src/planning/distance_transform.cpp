#include "formation/planning/distance_transform.h"

#include <cstddef>

namespace formation {
namespace {

// Where the parabolas of positions p < q meet, as numerator / denominator (> 0).
struct Meeting {
  std::int64_t numerator;
  std::int64_t denominator;
};

// One line of n cells, `stride` apart: out[i] = min over j of (i - j)^2 + in[j], where an
// in[j] of kNoObstacleSquaredCells has no parabola.
void transform_line(const std::int64_t* in, std::int64_t* out, std::ptrdiff_t stride, int n,
                    std::vector<int>& parabolas, std::vector<Meeting>& starts) {
  const auto f = [&](int j) { return in[j * stride]; };
  const auto meet = [&](int p, int q) {
    return Meeting{(f(q) + std::int64_t{q} * q) - (f(p) + std::int64_t{p} * p), 2 * std::int64_t{q - p}};
  };
  // a <= b, for fractions with positive denominators.
  const auto not_after = [](const Meeting& a, const Meeting& b) {
    return a.numerator * b.denominator <= b.numerator * a.denominator;
  };
  parabolas.clear();
  starts.clear();  // starts[k]: where parabola k begins to be the lowest; the first's is -inf
  for (int q = 0; q < n; ++q) {
    if (f(q) == kNoObstacleSquaredCells) continue;
    Meeting s{0, 1};
    while (!parabolas.empty()) {
      s = meet(parabolas.back(), q);
      if (parabolas.size() == 1 || !not_after(s, starts.back())) break;
      parabolas.pop_back();
      starts.pop_back();
    }
    parabolas.push_back(q);
    starts.push_back(s);
  }
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    if (parabolas.empty()) {
      out[i * stride] = kNoObstacleSquaredCells;
      continue;
    }
    // Parabola k + 1 takes over once i is past where it begins.
    while (k + 1 < parabolas.size() && starts[k + 1].numerator < std::int64_t{i} * starts[k + 1].denominator) ++k;
    const std::int64_t d = i - parabolas[k];
    out[i * stride] = d * d + f(parabolas[k]);
  }
}

}  // namespace

std::vector<std::int64_t> squared_distance_transform(const std::vector<std::uint8_t>& obstacle, int width, int height) {
  const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<std::int64_t> seeds(cells), columns(cells), result(cells);
  for (std::size_t i = 0; i < cells; ++i) seeds[i] = obstacle[i] != 0 ? 0 : kNoObstacleSquaredCells;
  std::vector<int> parabolas;
  std::vector<Meeting> starts;
  for (int x = 0; x < width; ++x) transform_line(&seeds[x], &columns[x], width, height, parabolas, starts);
  for (int y = 0; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    transform_line(&columns[row], &result[row], 1, width, parabolas, starts);
  }
  return result;
}

}  // namespace formation
