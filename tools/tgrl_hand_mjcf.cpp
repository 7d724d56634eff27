// tgrl_hand_mjcf: writes the MuJoCo scene generated from the hand URDF (what HandModel::load
// compiles), so that MuJoCo's `simulate` can open it:
//   tgrl_hand_mjcf [--urdf urdf/shadow_hand.urdf] [--out hand.xml] [--no-touch]
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>

#include "tgrl_envs/hand_model.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Dump the Shadow Hand pen scene (MJCF) generated from the URDF"};
  tgrl::envs::HandModelConfig cfg;
  std::string out;
  bool no_touch = false, check = true;
  app.add_option("--urdf", cfg.urdf_path, "URDF file (default: $TGRL_URDF or the source tree's)");
  app.add_option("--out", out, "output file (default: stdout)");
  app.add_option("--timestep", cfg.timestep, "simulation timestep (s)");
  app.add_flag("--no-touch", no_touch, "leave out the 92 touch sites and sensors");
  app.add_flag("!--no-check", check, "do not compile the result before writing it");
  CLI11_PARSE(app, argc, argv);
  cfg.touch_sensors = !no_touch;
  try {
    std::string xml;
    if (check) {
      const auto hand = tgrl::envs::HandModel::load(cfg);  // compiles: errors surface here
      xml = hand->mjcf();
      const mjModel* m = hand->model();
      std::cerr << "compiled: nbody " << m->nbody << " njnt " << m->njnt << " nu " << m->nu
                << " ntendon " << m->ntendon << " nsensor " << m->nsensor << " ngeom "
                << m->ngeom << "\n";
    } else {
      xml = tgrl::envs::generate_hand_mjcf(cfg.urdf_path, cfg);
    }
    if (out.empty()) {
      std::cout << xml;
    } else {
      std::ofstream f(out);
      if (!f) throw std::runtime_error("cannot write '" + out + "'");
      f << xml;
      std::cerr << "wrote " << out << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "tgrl_hand_mjcf: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
