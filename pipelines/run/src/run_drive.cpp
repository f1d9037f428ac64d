// `tcva run`'s drive and tune jobs, one per drive of the experiment plan
// (experiment_plan.h; table II and III): every reference policy, and
// every model of experiment.drive_seeds, drives drive.episodes on each of
// experiment.drive_worlds from the shared starts; with experiment.tune, each
// model's CEM is tuned on tune.world and every model drives again, tuned.
// Writes drive/<world>/<who>[_tuned]/ and tune/<who>/ (RunFolder). A drive of
// more than cluster.drive_episodes episodes is cut into blocks of episodes
// (blocks/ep<a>-<b>.json), which a merge job puts together.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>

#include "tcva/base/error.h"
#include "tcva/base/files.h"
#include "tcva/pipelines/drivers.h"
#include "tcva/pipelines/loop/drive.h"
#include "tcva/pipelines/run/jobs.h"
#include "tcva/schema/yaml_archive.h"

namespace fs = std::filesystem;

namespace tcva::pipelines {

namespace {

const worldgen::World& find_world(const std::vector<NamedWorld>& worlds, const std::string& name, const char* key) {
  for (const auto& w : worlds)
    if (w.name == name) return w.world;
  throw Error(fmt::format("{} names world '{}', which the run does not define", key, name));
}

// the config a drive receives: the run's (with its tuning's best.yaml merged
// in for a tuned drive), narrowed to the drive's inputs
TcvaConfig job_config(const LoadedConfig& lc, const RunFolder& rf, const PlannedDrive& d) {
  if (!d.tuned) return drive_inputs(lc.config, d);
  const fs::path best = rf.tune(d.driver.who) / "best.yaml";
  if (!fs::exists(best)) throw NotReady(fmt::format("job {}: no {} yet (job tune_{} makes it)", d.id, best.string(), d.driver.who));
  return drive_inputs(load_config(lc.file, lc.overrides, {best.string()}).config, d);
}

// a drive's or tuning's key: the digest of what its work receives (job_config:
// the run's config narrowed to the drive's inputs), the world, and the
// checkpoints it reads
std::string drive_key(const RunContext& ctx, const PlannedDrive& d) {
  std::string k = dump(job_config(ctx.loaded, ctx.folder, d)) + d.world + ctx.world_key;
  const std::string& models_from = ctx.config.experiment.models_from;
  for (const std::string& checkpoint : {d.checkpoint, d.lock_checkpoint}) {
    if (checkpoint.empty()) continue;
    const fs::path p = fs::path(checkpoint) / "state.json";
    if (!fs::exists(p))
      throw NotReady(fmt::format("job {}: no trained model at {} yet{}", d.id, checkpoint,
                                 models_from.empty() ? "" : " (run '" + models_from + "' trains it)"));
    k += files::read(p.string());
  }
  return files::digest(k);
}

DriveOptions drive_options(const TcvaConfig& run, const PlannedDrive& d) {
  DriveOptions o;
  o.checkpoint = d.checkpoint;
  o.lock_checkpoint = d.lock_checkpoint;
  o.progress = false;
  o.threads = run.threads;
  o.out_dir = d.out.string();
  return o;
}

// a line in the log every tenth of a job's episodes (a tuning's: at most, NLopt may stop sooner)
std::function<void(int, int)> episode_log(const std::string& id, bool tune = false) {
  const auto t0 = std::chrono::steady_clock::now();
  return [id, t0, tune](int done, int total) {
    if (total <= 0 || (done % std::max(1, total / 10) != 0 && done != total)) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    spdlog::info("job {}: {} episodes of {}{}, {:.0f} s elapsed, job ETA {:.0f} s", id, done, total, tune ? " at most" : "", s,
                 s / done * (total - done));
  };
}

std::string block_file(int a, int b) { return fmt::format("ep{}-{}.json", a, b); }

// a drive's files once all its blocks are there: the episodes in order, as one drive() writes them;
// files of an earlier, longer drive are removed
void merge_blocks(const TcvaConfig& c, const worldgen::World& world, const DriveOptions& o, const std::vector<std::pair<int, int>>& blocks) {
  const fs::path out(o.out_dir);
  std::vector<DrivenEpisode> episodes;
  std::set<std::string> keep_blocks, keep_episodes;
  for (const auto& [a, b] : blocks) {
    keep_blocks.insert(block_file(a, b));
    const fs::path block = out / "blocks" / block_file(a, b);
    for (const auto& e : nlohmann::json::parse(files::read(block.string()))) {
      try {
        episodes.push_back(driven_episode_from_json(e));
      } catch (const std::exception& x) {
        throw Error(block.string() + ": " + x.what() + " (delete it: its drive job makes it again)");
      }
    }
  }
  for (const auto& e : episodes) keep_episodes.insert(episode_file(e.index, e.metrics.seed));
  write_drive(c, world, o, episodes);
  auto prune = [](const fs::path& dir, const std::set<std::string>& keep) {
    if (fs::exists(dir))
      for (const auto& f : fs::directory_iterator(dir))
        if (!keep.count(f.path().filename().string())) fs::remove_all(f.path());
  };
  prune(out / "blocks", keep_blocks);
  prune(out / "episodes", keep_episodes);
  for (const auto& f : fs::directory_iterator(out)) {
    const std::string name = f.path().filename().string();
    const int strips = std::min(static_cast<int>(episodes.size()), c.drive.frame_strips);
    if (name.rfind("frames_", 0) == 0 && std::stoi(name.substr(7)) >= strips) fs::remove(f.path());
  }
}

// the jobs of one drive: one, or a block job per cluster.drive_episodes
// episodes and the merge (which keeps the drive's own ID)
void add_drive(const std::shared_ptr<RunContext>& ctx, JobGraph& g, const PlannedDrive& d, const std::vector<std::string>& deps) {
  const int n = static_cast<int>(episode_seeds(ctx->config.drive).size());
  const int per = ctx->config.cluster.drive_episodes;
  auto config = [ctx, &d] { return job_config(ctx->loaded, ctx->folder, d); };
  auto key = [ctx, &d] { return drive_key(*ctx, d); };
  auto world = [ctx, &d]() -> const worldgen::World& { return find_world(ctx->worlds(), d.world, "experiment.drive_worlds"); };
  const std::string phase = d.tuned ? "tuned_drive" : "drive";
  if (per <= 0 || per >= n) {
    g.add({d.id, phase, deps, key, [ctx, &d, config, world] {
             DriveOptions o = drive_options(ctx->config, d);
             o.on_episode = episode_log(d.id);
             fs::remove_all(o.out_dir);  // a redone drive leaves no episodes of the last one
             drive(config(), world(), o);
           }});
    return;
  }
  std::vector<std::string> block_ids;
  std::vector<std::pair<int, int>> blocks;
  for (int a = 0; a < n; a += per) {
    const int b = std::min(n, a + per) - 1;
    blocks.push_back({a, b});
    block_ids.push_back(fmt::format("{}_ep{}-{}", d.id, a, b));
    Job& added = g.add({block_ids.back(), phase, deps, [key, a, b] { return files::digest(key() + fmt::format(" {}-{}", a, b)); },
           [ctx, &d, config, world, a, b, id = block_ids.back()] {
             DriveOptions o = drive_options(ctx->config, d);
             o.on_episode = episode_log(id);
             nlohmann::json block = nlohmann::json::array();
             for (const auto& e : drive_episodes(config(), world(), o, a, b - a + 1)) block.push_back(to_json(e));
             files::write_atomic((fs::path(o.out_dir) / "blocks" / block_file(a, b)).string(), block.dump() + "\n");
           }});
    added.covered_by = d.id;  // a drive done in one piece before it was cut needs no blocks
  }
  g.add({d.id, phase + "_merge", block_ids, key,
         [ctx, &d, config, world, blocks] { merge_blocks(config(), world(), drive_options(ctx->config, d), blocks); }});
}

}  // namespace

// the plan's drives and tunings, in its order: references and models per
// world, then the tunings, then the tuned models per world
void add_drive_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  for (const PlannedDrive& d : ctx->plan.drives) {
    std::vector<std::string> deps{"worldgen"};
    deps.insert(deps.end(), d.trainings.begin(), d.trainings.end());
    if (d.tuned) deps.push_back("tune_" + d.driver.who);
    if (!d.tune) {
      add_drive(ctx, g, d, deps);
      continue;
    }
    g.add({d.id, "tune", deps, [ctx, &d] { return drive_key(*ctx, d); },
           [ctx, &d] {
             const TcvaConfig c = job_config(ctx->loaded, ctx->folder, d);
             DriveOptions o = drive_options(ctx->config, d);
             o.on_episode = episode_log(d.id, true);
             tune(c, find_world(ctx->worlds(), c.tune.world, "tune.world"), o);
           }});
  }
}

}  // namespace tcva::pipelines
