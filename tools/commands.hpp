// The subcommands of the gancnmp tool; each returns the process exit status.
#pragma once

#include <string>
#include <vector>

namespace gancnmp::cli {

using Argv = std::vector<std::string>;
int cmd_train(const Argv& args);
int cmd_correct(const Argv& args);   // also `complete` (second argument true)
int cmd_complete(const Argv& args);
int cmd_group(const Argv& args);
int cmd_latent(const Argv& args);
int cmd_eval(const Argv& args);
int cmd_bench(const Argv& args);
int cmd_figure(const Argv& args);
int cmd_measure(const Argv& args);   // cmd_measure.cpp: every measure of docs/RESULTS.md for one model
int cmd_report(const Argv& args);    // cmd_report.cpp: measure files -> docs/results tables and figures
int cmd_scaling(const Argv& args);   // cmd_scaling.cpp: cost vs observations, targets, batch
int cmd_realeval(const Argv& args);  // cmd_realeval.cpp: the product's bars on all real drawings
int cmd_teach(const Argv& args);     // cmd_teach.cpp: a shape of one's own from a few drawings
int cmd_forget(const Argv& args);    // cmd_teach.cpp: a taught shape taken out again
int cmd_fewshot(const Argv& args);   // cmd_fewshot.cpp: teaching measured on real gestures, beside $1


}  // namespace gancnmp::cli
