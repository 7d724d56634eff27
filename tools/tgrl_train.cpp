// tgrl_train: trains one configuration in-process.
//   tgrl_train --config config/tiger_door/tgrl.yaml --seed 1 --out runs/td_tgrl_s1 [--resume] [key=value ...]
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "run_setup.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Train a TGRL (or baseline) student in-process"};
  std::string config, out = "runs/latest";
  uint64_t seed = 0;
  bool resume = false;
  std::vector<std::string> overrides;
  app.add_option("--config", config, "YAML run configuration (config/<env>/<algo>.yaml)")->required();
  auto* seed_opt = app.add_option("--seed", seed, "seed (overrides the file's `seed`)");
  app.add_option("--out", out, "output directory: metrics.csv, final_eval.json, policy.pt, checkpoint.tgrl, run_info.yaml");
  app.add_flag("--resume", resume, "continue exactly from <out>/checkpoint.tgrl if it exists");
  app.add_option("overrides", overrides, "key=value overrides, e.g. algo.alpha=1 train.env_steps=5000");
  CLI11_PARSE(app, argc, argv);
  try {
    const uint64_t* sp = seed_opt->count() ? &seed : nullptr;
    tgrl::RunSetup run = tgrl::build_run_from_file(config, overrides, out, sp);
    const std::string ckpt = run.trainer->checkpoint_path();
    if (resume && std::filesystem::exists(ckpt)) {
      run.trainer->load_checkpoint(ckpt);
      std::cout << "resumed from " << ckpt << " at env step " << run.trainer->env_steps() << std::endl;
    }
    std::string command;
    for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
    tgrl::record_run_start(out, run, command);
    run.trainer->run();
  } catch (const tgrl::ConfigError& e) {
    std::cerr << "config error: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
