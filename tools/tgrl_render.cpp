// tgrl_render: writes one noiseless frame of an environment to a PNG file.
//   tgrl_render --env tiger_door [--seed N] [--press] --out frame.png [--scale K]
//   tgrl_render --env lava_crossing|memory [--seed N] [--view] --out frame.png [--scale K]
#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <iostream>

#include "tgrl_envs/png.hpp"
#include "tgrl_envs/lava_crossing.hpp"
#include "tgrl_envs/memory.hpp"
#include "tgrl_envs/registry.hpp"
#include "tgrl_envs/tiger_door.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Render an environment's first frame (after reset) to a PNG file"};
  std::string env_name = "tiger_door", out;
  uint64_t seed = 0;
  bool press = false, view = false;
  int scale = 8;
  app.add_option("--env", env_name, "environment name")->capture_default_str();
  app.add_option("--seed", seed, "episode seed")->capture_default_str();
  app.add_flag("--press", press, "walk to the button first (tiger_door), revealing goal and trap");
  app.add_flag("--view", view, "the student's egocentric view instead of the map (lava_crossing, memory)");
  app.add_option("--out", out, "output PNG file")->required();
  app.add_option("--scale", scale, "integer upscaling factor (nearest neighbour)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    YAML::Node section(YAML::NodeType::Map);
    section["name"] = env_name;
    auto env = tgrl::envs::make_env(tgrl::ConfigReader(section, "command line", "env"));
    std::vector<uint8_t> rgb;
    int w = 0, h = 0;
    auto write = [&](const std::string& what) {
      tgrl::envs::write_png_rgb8(out, tgrl::envs::upscale_rgb8(rgb, w, h, scale), w * scale, h * scale);
      std::cout << "wrote " << out << " (" << w * scale << "x" << h * scale << ", seed " << seed << what << ")\n";
    };
    // The heading gridworlds: the map after reset, or the student's view.
    if (auto* lava = dynamic_cast<tgrl::envs::LavaCrossing*>(env.get())) {
      lava->reset(seed);
      view ? lava->render_view_rgb(rgb, w, h) : lava->render_rgb(rgb, w, h);
      write(", " + std::to_string(lava->rivers().size()) + " rivers");
      return 0;
    }
    if (auto* mem = dynamic_cast<tgrl::envs::Memory*>(env.get())) {
      mem->reset(seed);
      view ? mem->render_view_rgb(rgb, w, h) : mem->render_rgb(rgb, w, h);
      write(std::string(", cue ") + (mem->cue() == tgrl::envs::Memory::kKey ? "key" : "ball") + ", start x " +
            std::to_string(mem->pose().x));
      return 0;
    }
    auto* door = dynamic_cast<tgrl::envs::TigerDoor*>(env.get());
    if (!door) {
      std::cerr << "tgrl_render: environment '" << env_name << "' has no renderer\n";
      return 1;
    }
    door->reset(seed);
    if (press) {
      // A fixed path from the start (1,1) down to the button (1,4).
      for (int i = 0; i < 3; ++i) door->step({2.0f});
    }
    door->render_rgb(rgb, w, h);
    tgrl::envs::write_png_rgb8(out, tgrl::envs::upscale_rgb8(rgb, w, h, scale), w * scale,
                               h * scale);
    std::cout << "wrote " << out << " (" << w * scale << "x" << h * scale << ", seed " << seed
              << ", goal door " << door->goal_index() << (door->lit() ? ", lit" : "") << ")\n";
  } catch (const std::exception& e) {
    std::cerr << "tgrl_render: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
