// gancnmp train: trains a model with a live progress line, a CSV loss log, periodic atomic
// checkpoints (OUT.ckpt.json, holding the optimiser state), clean Ctrl-C and --resume.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <unistd.h>

#include "args.hpp"
#include "atomic_file.hpp"
#include "commands.hpp"
#include "gancnmp.hpp"

namespace gancnmp::cli {

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

const char* kHelp =
    "usage: gancnmp train --out FILE [options]\n"
    "  --mode gan|cnmp        GAN-CNMP (L_rec + L_D + L_G, default) or plain CNMP (L_rec)\n"
    "  --steps N              optimisation steps (default 30000)\n"
    "  --batch N              drawings per step (default 32)\n"
    "  --seed S               random seed: same seed, same model on one machine (default 1)\n"
    "  --lr X                 Adam learning rate at the start (default 1e-3)\n"
    "  --lr-final X           ... cosine-decayed to this at the end (default 1e-5)\n"
    "  --d-lr X               discriminator learning rate, constant (default 1e-4, the paper's)\n"
    "  --gan-weight X         weight of L_G in the generator loss (default 1)\n"
    "  --curvature-weight X   weight of a curvature term (bend as the clean target bends) added to\n"
    "                         L_rec (default 0, the paper's: none)\n"
    "  --instance-noise S     Gaussian noise of standard deviation S (model frame, box [-0.5, 0.5]) on\n"
    "                         every input of the discriminator, real and generated (default 0: none)\n"
    "  --instance-noise-final S  ... going linearly to this at the last step (default 0: annealed away)\n"
    "  --gradient-penalty G   R1 penalty (G/2) E ||d logit_D / d x||^2 over the discriminator's real\n"
    "                         inputs, added to L_D (default 0: none)\n"
    "  --partial-prob X       share of batches observing one stretch of the loop (default 0.3)\n"
    "  --pool N               human-like training strokes per class (default 1024)\n"
    "  --roughness X          their roughness is U(0, X) (default 2; 1 = a typical quick stroke)\n"
    "  --max-obs N            1..N observations per training drawing (default 25, as the paper)\n"
    "  --activation NAME      the CNMP's hidden layers: relu (default, the paper's), tanh or softplus\n"
    "                         (smooth: the output is no polygon in t)\n"
    "  --time-features K      t fed to the CNMP as K (sin, cos) pairs of 2 pi k t, k = 1..K, which meet\n"
    "                         at t = 0 and 1 as the closed loops do (default 0: t itself, the paper's)\n"
    "  --discriminator KIND   what the GAN's discriminator judges: window (default, the paper's 11-step\n"
    "                         windows) or outline (whole outlines, all M timesteps, given the class)\n"
    "  --out FILE             the trained model (JSON), written atomically\n"
    "  --log FILE.csv         loss log: step,rec,d,g,lr,steps_per_s,elapsed_s\n"
    "  --checkpoint-every N   steps between checkpoints to OUT.ckpt.json (default 2000)\n"
    "  --resume               continue from OUT.ckpt.json (same settings)\n"
    "  --quiet                no progress line\n"
    "Ctrl-C stops after the current step and saves a checkpoint; --resume continues from it.\n";

std::string format_eta(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

int cmd_train(const Argv& argv) {
  const Args a(argv, {"--mode", "--steps", "--batch", "--seed", "--lr", "--lr-final", "--d-lr", "--gan-weight",
                      "--curvature-weight", "--instance-noise", "--instance-noise-final", "--gradient-penalty",
                      "--partial-prob", "--pool", "--max-obs", "--roughness", "--activation", "--time-features",
                      "--discriminator", "--out", "--log", "--checkpoint-every"},
               {"--resume", "--quiet"});
  if (a.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!a.has("--out")) throw UsageError("--out FILE is required");
  const std::string out = a.str("--out");
  const std::string ckpt = out + ".ckpt.json";

  ModelConfig config;
  TrainingInfo info;
  info.mode = a.str("--mode", "gan");
  if (info.mode != "gan" && info.mode != "cnmp") throw UsageError("--mode must be gan or cnmp, got '" + info.mode + "'");
  info.steps = a.integer("--steps", 30000, 1, 100000000);
  info.batch = static_cast<int>(a.integer("--batch", 32, 1, 4096));
  info.seed = static_cast<std::uint64_t>(a.integer("--seed", 1, 0, (1LL << 62)));
  info.lr = a.number("--lr", 1e-3, 1e-8, 1.0);
  info.lr_final = a.number("--lr-final", 1e-5, 0.0, 1.0);
  info.gan_weight = a.number("--gan-weight", 1.0, 0.0, 1000.0);
  info.curvature_weight = a.number("--curvature-weight", 0.0, 0.0, 1000.0);
  info.instance_noise = a.number("--instance-noise", 0.0, 0.0, 1.0);
  info.instance_noise_final = a.number("--instance-noise-final", 0.0, 0.0, 1.0);
  if ((info.instance_noise > 0 || info.instance_noise_final > 0) && info.mode != "gan")
    throw UsageError("--instance-noise needs --mode gan (a CNMP has no discriminator)");
  info.gradient_penalty = a.number("--gradient-penalty", 0.0, 0.0, 1000.0);
  if (info.gradient_penalty > 0 && info.mode != "gan")
    throw UsageError("--gradient-penalty needs --mode gan (a CNMP has no discriminator)");
  info.d_lr = a.number("--d-lr", 1e-4, 0.0, 1.0);
  info.partial_prob = a.number("--partial-prob", 0.3, 0.0, 1.0);
  info.pool_per_class = static_cast<int>(a.integer("--pool", 1024, 1, 100000));
  info.max_roughness = a.number("--roughness", 2.0, 0.0, 10.0);
  config.max_obs = static_cast<int>(a.integer("--max-obs", 25, 1, config.timesteps - 1));
  if (a.has("--activation")) {
    const std::optional<Activation> act = activation_from_name(a.str("--activation"));
    if (!act) throw UsageError(std::string("--activation must be ") + kActivationNames + ", got '" + a.str("--activation") + "'");
    config.cnmp.activation = *act;
  }
  config.cnmp.time_features = static_cast<int>(a.integer("--time-features", 0, 0, kMaxTimeFeatures));
  if (a.has("--discriminator")) {
    const std::optional<DiscriminatorInput> d = discriminator_input_from_name(a.str("--discriminator"));
    if (!d)
      throw UsageError(std::string("--discriminator must be ") + kDiscriminatorInputNames + ", got '" +
                       a.str("--discriminator") + "'");
    if (info.mode != "gan") throw UsageError("--discriminator needs --mode gan (a CNMP has no discriminator)");
    config.discriminator_input = *d;
  }
  const long long every = a.integer("--checkpoint-every", 2000, 1, 100000000);
  const bool quiet = a.has("--quiet");

  Trainer trainer(config, info);
  double elapsed_before = 0;
  if (a.has("--resume")) {
    if (!file_exists(ckpt)) throw std::runtime_error("--resume: no checkpoint " + ckpt);
    LoadedModel loaded = model_from_json(read_file(ckpt, kMaxModelFileBytes));
    if (!loaded.checkpoint) throw std::runtime_error(ckpt + " holds no optimiser state");
    const TrainingInfo& was = loaded.model.training;
    const CnmpShape& net = loaded.model.config.cnmp;
    if (was.mode != info.mode || was.seed != info.seed || was.batch != info.batch || was.steps != info.steps ||
        was.pool_per_class != info.pool_per_class || loaded.model.config.max_obs != config.max_obs ||
        was.curvature_weight != info.curvature_weight || was.instance_noise != info.instance_noise ||
        was.instance_noise_final != info.instance_noise_final || was.gradient_penalty != info.gradient_penalty ||
        net.activation != config.cnmp.activation ||
        net.time_features != config.cnmp.time_features ||
        loaded.model.config.discriminator_input != config.discriminator_input)
      throw std::runtime_error("--resume: " + ckpt + " was made with other settings (mode " + was.mode + ", steps " +
                               std::to_string(was.steps) + ", seed " + std::to_string(was.seed) + ", activation " +
                               activation_name(net.activation) + ", time features " +
                               std::to_string(net.time_features) + ", discriminator " +
                               discriminator_input_name(loaded.model.config.discriminator_input) +
                               ", instance noise " + short_number(was.instance_noise) + " to " +
                               short_number(was.instance_noise_final) + ", gradient penalty " +
                               short_number(was.gradient_penalty) + "); pass the same flags");
    trainer.restore(loaded.model, *loaded.checkpoint);
    elapsed_before = was.wall_seconds;
    std::fprintf(stderr, "resuming %s from step %lld\n", ckpt.c_str(), trainer.step_count());
  }

  std::unique_ptr<std::ofstream> log;
  if (a.has("--log")) {
    const bool append = a.has("--resume") && file_exists(a.str("--log"));
    log = std::make_unique<std::ofstream>(a.str("--log"), append ? std::ios::app : std::ios::trunc);
    if (!*log) throw std::runtime_error("cannot write " + a.str("--log"));
    if (!append) *log << "step,rec,d,g,lr,steps_per_s,elapsed_s\n";
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const bool tty = ::isatty(2);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto last_print = t0;
  const long long first = trainer.step_count();
  StepLosses avg;
  int avg_n = 0;
  auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };

  auto save = [&](bool final_model) {
    Model m = trainer.snapshot();
    m.training.wall_seconds = elapsed_before + elapsed();
    write_file_atomic(ckpt, model_to_json(m, &trainer.optimizer_state()));
    if (final_model) write_file_atomic(out, model_to_json(m));
  };

  while (trainer.step_count() < info.steps && !g_stop) {
    const StepLosses l = trainer.step();
    avg.rec += l.rec, avg.d += l.d, avg.g += l.g, ++avg_n;
    const long long s = trainer.step_count();
    const double rate = (s - first) / std::max(elapsed(), 1e-9);
    if (log && (s % 100 == 0 || s == info.steps)) {
      *log << s << ',' << avg.rec / avg_n << ',' << avg.d / avg_n << ',' << avg.g / avg_n << ',' << trainer.current_lr()
           << ',' << rate << ',' << elapsed_before + elapsed() << '\n';
    }
    const auto now = clock::now();
    if (!quiet && (std::chrono::duration<double>(now - last_print).count() > (tty ? 0.25 : 5.0) || s == info.steps)) {
      last_print = now;
      std::fprintf(stderr, "%sstep %lld/%lld  rec %.4f  d %.4f  g %.4f  lr %.1e  %.0f steps/s  ETA %s%s",
                   tty ? "\r" : "", s, info.steps, avg.rec / avg_n, avg.d / avg_n, avg.g / avg_n, trainer.current_lr(),
                   rate, format_eta((info.steps - s) / std::max(rate, 1e-9)).c_str(), tty ? "   " : "\n");
    }
    if (s % 100 == 0) avg = {}, avg_n = 0;
    if (s % every == 0 && s < info.steps) {
      save(false);
      if (log) log->flush();
    }
  }
  if (log) log->flush();
  if (!quiet && tty) std::fputc('\n', stderr);
  if (g_stop) {
    save(false);
    std::fprintf(stderr, "interrupted at step %lld: checkpoint saved to %s; continue with the same flags and --resume\n",
                 trainer.step_count(), ckpt.c_str());
    return 130;
  }
  save(true);
  std::fprintf(stderr, "trained %lld steps in %.1f s; model written to %s\n", trainer.step_count(),
               elapsed_before + elapsed(), out.c_str());
  return 0;
}

}  // namespace gancnmp::cli
