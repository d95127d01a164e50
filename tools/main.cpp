// gancnmp: train GAN-CNMP models and use them from the command line.
#include <cstdio>
#include <exception>
#include <string>

#include "args.hpp"
#include "commands.hpp"

namespace {

const char* kUsage =
    "usage: gancnmp <command> [options]   (gancnmp <command> --help for its options)\n"
    "\n"
    "commands:\n"
    "  train     train a GAN-CNMP or plain CNMP model, with progress, CSV log, checkpoints\n"
    "  teach     teach a model a shape of your own from a few drawings of it\n"
    "  forget    take a taught shape out of a model\n"
    "  correct   auto-correct strokes: JSON Lines on stdin -> JSON Lines on stdout\n"
    "  complete  auto-complete partial strokes (same formats)\n"
    "  group     split whole drawings into shapes and correct each one\n"
    "  latent    print the CNMP latent vector of each stroke\n"
    "  eval      measure a model on human-like strokes (and Quick, Draw! files)\n"
    "  bench     training steps/s and auto-correct latency (optionally against PyTorch)\n"
    "  figure    before/after picture of real strokes (SVG)\n"
    "  measure   every measure of docs/RESULTS.md for one model (JSON)\n"
    "  report    measure files and training logs -> Markdown tables and SVG figures\n"
    "  scaling   how inference and training cost grow with observations, targets, batch\n"
    "  realeval  the product's bars on all real drawings (Quick, Draw!, unistroke gestures)\n"
    "  fewshot   gestures taught from 1, 3, 5, 10 drawings of one person, beside the $1 recogniser\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace gancnmp::cli;
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string cmd = argv[1];
  const Argv rest(argv + 2, argv + argc);
  try {
    if (cmd == "train") return cmd_train(rest);
    if (cmd == "teach") return cmd_teach(rest);
    if (cmd == "forget") return cmd_forget(rest);
    if (cmd == "correct") return cmd_correct(rest);
    if (cmd == "complete") return cmd_complete(rest);
    if (cmd == "group") return cmd_group(rest);
    if (cmd == "latent") return cmd_latent(rest);
    if (cmd == "eval") return cmd_eval(rest);
    if (cmd == "bench") return cmd_bench(rest);
    if (cmd == "figure") return cmd_figure(rest);
    if (cmd == "measure") return cmd_measure(rest);
    if (cmd == "report") return cmd_report(rest);
    if (cmd == "scaling") return cmd_scaling(rest);
    if (cmd == "realeval") return cmd_realeval(rest);
    if (cmd == "fewshot") return cmd_fewshot(rest);
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    std::fprintf(stderr, "gancnmp: unknown command '%s'\n\n%s", cmd.c_str(), kUsage);
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "gancnmp %s: %s\n", cmd.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gancnmp %s: %s\n", cmd.c_str(), e.what());
    return 1;
  }
}
