// Shared pieces of the MiniGrid-style gridworlds (Lava Crossing, Memory): an agent with a
// heading and the three actions turn left / turn right / forward, the egocentric view, tile
// rendering with pixel noise, and the shortest-path search over (x, y, heading) used by the
// oracle teachers. x to the right, y down (as in tiger_door.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "tgrl_core/config.hpp"
#include "tgrl_core/types.hpp"

namespace tgrl::envs::grid {

/// Actions, in MiniGrid's order.
enum Action : int { kTurnLeft = 0, kTurnRight = 1, kForward = 2 };
constexpr int kNumActions = 3;

/// Headings, in MiniGrid's order: 0 east, 1 south, 2 west, 3 north. Turning right adds 1.
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

struct Pose {
  int x = 0, y = 0, dir = 0;
  bool operator==(const Pose& o) const { return x == o.x && y == o.y && dir == o.dir; }
  bool operator!=(const Pose& o) const { return !(*this == o); }
};

inline int turn_left(int dir) { return (dir + 3) % 4; }
inline int turn_right(int dir) { return (dir + 1) % 4; }

/// The world cell shown at column `col` (0..view-1, left to right) and row `row` (0..view-1, top
/// to bottom) of the egocentric view of an agent at `p`: the agent sits at (view/2, view-1) and
/// faces up, so row view-1-k is k cells ahead and column view/2+l is l cells to its right.
void view_to_world(const Pose& p, int view, int col, int row, int& wx, int& wy);

/// The pose after `action` (turn left / turn right / forward) from `p`; a forward move into a cell
/// for which `blocked(x, y)` is true keeps the pose.
template <class Blocked>
Pose step_pose(const Pose& p, int action, Blocked blocked) {
  if (action == kTurnLeft) return {p.x, p.y, turn_left(p.dir)};
  if (action == kTurnRight) return {p.x, p.y, turn_right(p.dir)};
  const int nx = p.x + kDx[p.dir], ny = p.y + kDy[p.dir];
  return blocked(nx, ny) ? p : Pose{nx, ny, p.dir};
}

/// The egocentric view of `p` as one-hot cell types: entry (row * view + col) * types +
/// type_at(wx, wy) is 1 for the world cell (wx, wy) shown at (col, row).
template <class TypeAt>
Vec view_one_hot(const Pose& p, int view, int types, TypeAt type_at) {
  Vec v(static_cast<size_t>(view) * view * types, 0.0f);
  for (int row = 0; row < view; ++row)
    for (int col = 0; col < view; ++col) {
      int wx = 0, wy = 0;
      view_to_world(p, view, col, row, wx, wy);
      v[(row * view + col) * types + type_at(wx, wy)] = 1.0f;
    }
  return v;
}

/// Reads the `env:` keys every gridworld has into `c` (defaults: c's values): `obs`, "pixels" or
/// "vector" (into c.obs, an enum with Pixels and Vector); `noise` in [0, 1]; `max_steps` in
/// [1, 10000].
template <class GridConfig>
void read_common_keys(ConfigReader& r, GridConfig& c) {
  using Obs = typename GridConfig::Obs;
  const std::string def = c.obs == Obs::Vector ? "vector" : "pixels";
  c.obs = r.get_enum("obs", def, {"pixels", "vector"}) == "vector" ? Obs::Vector : Obs::Pixels;
  c.noise = r.get_double("noise", c.noise, 0.0, 1.0);
  c.max_steps = static_cast<int>(r.get_int("max_steps", c.max_steps, 1, 10000));
}

/// Decodes one discrete action (a single float holding an integer in 0..n-1) or throws
/// InvalidInput naming `who`.
int parse_discrete_action(const Vec& action, int n, const char* who);

/// Index of the single 1 in v[begin, begin+n) (entries must be exactly 0 or 1); throws
/// InvalidInput naming `who` and `what` unless exactly one entry is 1.
int decode_one_hot(const Vec& v, size_t begin, int n, const char* who, const char* what);

// ---------------------------------------------------------------------------------------------
// Pictures

struct Rgb {
  float r = 0, g = 0, b = 0;
};
constexpr Rgb kWallColour{0.5f, 0.5f, 0.5f};
constexpr Rgb kFloorColour{0.0f, 0.0f, 0.0f};
constexpr Rgb kAgentColour{1.0f, 0.0f, 0.0f};
constexpr Rgb kLavaColour{1.0f, 0.5f, 0.0f};
constexpr Rgb kGoalColour{0.0f, 1.0f, 0.0f};
constexpr Rgb kKeyColour{1.0f, 1.0f, 0.0f};
constexpr Rgb kBallColour{0.0f, 0.4f, 1.0f};

constexpr int kTile = 6;  // pixels per cell side

/// A picture of w x h cells, kTile pixels each, stored row-major as RGB floats in [0, 1].
struct TileImage {
  int cells_w = 0, cells_h = 0;
  std::vector<Rgb> px;  // (cells_h * kTile) rows of (cells_w * kTile) pixels
  TileImage(int w, int h) : cells_w(w), cells_h(h), px(static_cast<size_t>(w * kTile) * h * kTile) {}
  int width() const { return cells_w * kTile; }
  int height() const { return cells_h * kTile; }
  /// Fills cell (cx, cy) with one colour.
  void fill_cell(int cx, int cy, Rgb c);
  /// Draws the agent as a triangle pointing in heading `dir` over cell (cx, cy).
  void draw_agent(int cx, int cy, int dir);
  /// CHW floats (plane r, then g, then b) plus N(0, noise) per value clipped to [0, 1].
  Vec to_chw(double noise, std::mt19937_64& rng) const;
  /// Row-major RGB8, 3 bytes per pixel.
  std::vector<uint8_t> to_rgb8() const;
  /// The same into `rgb`, with the picture's size in pixels.
  void to_rgb8(std::vector<uint8_t>& rgb, int& width, int& height) const {
    rgb = to_rgb8();
    width = this->width();
    height = this->height();
  }
};

/// The egocentric view of `p` as a picture: cell (col, row) in colour_at(wx, wy) of the world
/// cell it shows, the agent at the bottom centre facing up.
template <class ColourAt>
TileImage view_picture(const Pose& p, int view, ColourAt colour_at) {
  TileImage img(view, view);
  for (int row = 0; row < view; ++row)
    for (int col = 0; col < view; ++col) {
      int wx = 0, wy = 0;
      view_to_world(p, view, col, row, wx, wy);
      img.fill_cell(col, row, colour_at(wx, wy));
    }
  img.draw_agent(view / 2, view - 1, 3);  // heading 3: north, i.e. up
  return img;
}

/// The whole w x h map as a picture, cell (x, y) in colour_at(x, y), with the agent at `p`.
template <class ColourAt>
TileImage map_picture(int w, int h, const Pose& p, ColourAt colour_at) {
  TileImage img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.fill_cell(x, y, colour_at(x, y));
  img.draw_agent(p.x, p.y, p.dir);
  return img;
}

// ---------------------------------------------------------------------------------------------
// Shortest paths over (x, y, heading)

/// What a cell is to the path search.
enum class Cell : uint8_t {
  kFree,     // can be stood on
  kBlocked,  // never entered (walls, objects, and cells to avoid such as lava)
  kTarget,   // entering it ends the search
};

/// Shortest paths on a w x h map (cells row-major, index y * w + x) to the nearest target cell,
/// for the turn-left / turn-right / forward dynamics where a forward move into a blocked cell
/// keeps the pose.
class HeadingPaths {
 public:
  HeadingPaths() = default;
  HeadingPaths(int w, int h, std::vector<Cell> cells);

  /// Number of actions from `p` to a target; 0 on a target; -1 if no target is reachable.
  int distance(const Pose& p) const;
  /// The first action of a shortest path from `p` (ties: forward, then left, then right), or -1
  /// when `p` is on a target or no target is reachable.
  int best_action(const Pose& p) const;
  /// The pose after `action` from `p` under the search's dynamics.
  Pose next(const Pose& p, int action) const;
  const std::vector<Cell>& cells() const { return cells_; }

 private:
  int index(int x, int y, int dir) const { return ((y * w_) + x) * 4 + dir; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < w_ && y < h_; }
  int w_ = 0, h_ = 0;
  std::vector<Cell> cells_;
  std::vector<int> dist_;
};

}  // namespace tgrl::envs::grid
