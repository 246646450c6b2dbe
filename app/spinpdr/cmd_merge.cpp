#include <iostream>
#include <memory>

#include "commands.h"
#include "spinpdr/batch/merge.h"

namespace spinpdr::app {
namespace {

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool move = false;
  bool quiet = false;
};

int merge_command(const MergeArgs& args) {
  try {
    batch::MergeOptions options;
    options.move = args.move;
    const auto merged = batch::merge_outputs(args.dirs, args.out, options);
    for (const auto& w : batch::finish_batch(args.out, render::RenderOptions{}))
      std::cerr << "spinpdr merge: warning: " << w << "\n";
    if (!args.quiet)
      std::cout << "merged " << merged.runs.size() << " runs (" << merged.runs_failed << " failed"
                << (merged.interrupted ? ", some shard was interrupted" : "") << ") from "
                << args.dirs.size() << " folders into " << args.out
                << "/summary.csv and summary.json\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "spinpdr merge: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Action add_merge_command(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand("merge", "Merge the outputs of sharded batch runs into one");
  cmd->add_option("dirs", args->dirs, "Output folders of 'spinpdr run --shard K/N' (or of runs)")
      ->required();
  cmd->add_option("-o,--out", args->out, "Merged output folder")->required();
  cmd->add_flag("--move", args->move, "Move the run folders instead of copying them");
  cmd->add_flag("--quiet", args->quiet, "Print errors only");
  cmd->footer(
      "Copies every run folder into OUT (refusing a run name seen twice or a folder that exists\n"
      "there already) and writes one OUT/summary.csv and summary.json. Shards must all be\n"
      "there, from one batch INI; their runs are put back in batch order, so the merge of\n"
      "--shard 0/N ... N-1/N equals the output of the batch run in one go.\n"
      "Exit status: 0, or 1 when the inputs cannot be merged.");
  return [args] { return merge_command(*args); };
}

}  // namespace spinpdr::app
