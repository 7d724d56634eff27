// tgrl_checkpoint: inspect a run's checkpoint, or copy it without its replay buffer.
//   tgrl_checkpoint info <checkpoint.tgrl>
//   tgrl_checkpoint strip-buffer <checkpoint.tgrl> <out.tgrl>
// A long run's buffer is most of its checkpoint (about 1 GB for the hand teacher at 1M env steps).
// The stripped copy keeps the networks, optimizers, counters, RNG, metrics and stats: copy it into a
// new --out folder as checkpoint.tgrl and `tgrl_train --resume` continues from it on another
// machine, with an empty buffer. That resume is not exact (the trainer warns); raise
// train.start_episodes on that resume to refill the buffer before updates start again.
#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>

#include "tgrl_core/checkpoint.hpp"

namespace {

void print_info(const std::string& path) {
  const tgrl::Sections s = tgrl::read_checkpoint(path);  // checks every section's checksum
  for (auto& kv : s) std::cout << kv.first << ": " << kv.second.size() << " bytes\n";
  if (const std::string* trainer = tgrl::find_section(s, "trainer")) {
    std::istringstream is(*trainer);
    tgrl::TrainerCounters c;
    if (!tgrl::read_counters(is, c)) throw std::runtime_error(path + ": corrupt trainer section");
    std::cout << "env_steps " << c.env_steps << " episodes " << c.episodes << " iterations " << c.iterations
              << " updates " << c.updates << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Inspect a tgrl checkpoint or copy it without its replay buffer"};
  app.require_subcommand(1);
  std::string in, out;
  auto* info = app.add_subcommand("info", "list the sections and the trainer's counters");
  info->add_option("checkpoint", in, "checkpoint file")->required();
  auto* strip = app.add_subcommand("strip-buffer", "write a copy without the replay buffer");
  strip->add_option("checkpoint", in, "checkpoint file")->required();
  strip->add_option("out", out, "output file (written atomically)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    if (info->parsed()) {
      print_info(in);
      return 0;
    }
    tgrl::Sections s = tgrl::read_checkpoint(in);
    if (!tgrl::find_section(s, "buffer")) throw std::runtime_error(in + ": checkpoint has no buffer section");
    tgrl::Sections kept;
    for (auto& kv : s)
      if (kv.first != "buffer") kept.push_back(std::move(kv));
    tgrl::write_checkpoint(out, kept);
    print_info(out);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
