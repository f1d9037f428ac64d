// `tcva run`'s drive and tune jobs (table II): every reference policy, and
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

// one stage of the drive phase: who drives where, and how much simulated time it is
struct DriveJob {
  std::string stage, who, world;  // world: empty for a tune job
  DrivePolicy policy = DrivePolicy::planner;
  DriveLock lock = DriveLock::policy;  // drive.lock of the job
  std::string checkpoint;         // planner: best/ of the model
  std::string lock_checkpoint;    // planner with plan.lock two_stage: best/ of its lock network
  bool tuned = false;             // with the CEM parameters tune found for `who`
  bool tune = false;              // a tune job (on tune.world)
  std::vector<std::string> deps;  // the jobs that make its models (and its tuning)
};

// what a drive or tune stage depends on: the vehicle, the loop, the camera,
// the exploration (the references' policy, and the planner's throttle), the
// planner and model (for the planner), the world, and the episodes: drive's
// (who drives is the job's, not drive.policy) or, for a tune job, tune's alone
std::string drive_key(const TcvaConfig& c, const DriveJob& j, const std::string& world_key) {
  std::string k = schema::to_yaml_string(c.vehicle) + schema::to_yaml_string(c.sim) + schema::to_yaml_string(c.camera) +
                  schema::to_yaml_string(c.render) + schema::to_yaml_string(c.collect.exploration) + schema::name_of(j.policy) + j.world + world_key;
  auto input = [&](const std::string& checkpoint) {
    const fs::path p = fs::path(checkpoint) / "state.json";
    if (!fs::exists(p))
      throw NotReady(fmt::format("job {}: no trained model at {} yet{}", j.stage, checkpoint,
                                 c.experiment.models_from.empty() ? "" : " (run '" + c.experiment.models_from + "' trains it)"));
    return files::read(p.string());
  };
  if (j.policy == DrivePolicy::planner) k += schema::to_yaml_string(c.plan) + input(j.checkpoint);
  if (!j.lock_checkpoint.empty()) k += input(j.lock_checkpoint);
  if (j.tune) {
    k += schema::to_yaml_string(c.tune);
  } else {
    // who drives is the job's: drive.policy keyed as empty, as the key has always had it
    DriveConfig d = c.drive;
    d.lock = j.lock;
    YAML::Node n = schema::to_yaml(d);
    n["policy"] = "";
    k += schema::emit(n);
  }
  return files::digest(k);
}

const worldgen::World& find_world(const std::vector<NamedWorld>& worlds, const std::string& name, const char* key) {
  for (const auto& w : worlds)
    if (w.name == name) return w.world;
  throw Error(fmt::format("{} names world '{}', which the run does not define", key, name));
}

// the config a job drives with: the run's, or the run's with tune's best.yaml merged in
TcvaConfig job_config(const LoadedConfig& lc, const RunFolder& rf, const DriveJob& j) {
  TcvaConfig c = lc.config;
  if (j.tuned) {
    const fs::path best = rf.tune(j.who) / "best.yaml";
    if (!fs::exists(best)) throw NotReady(fmt::format("job {}: no {} yet (job tune_{} makes it)", j.stage, best.string(), j.who));
    c = load_config(lc.file, lc.overrides, {best.string()}).config;
  }
  c.drive.policy = j.policy;
  c.drive.lock = j.lock;
  return c;
}

DriveOptions drive_options(const RunFolder& rf, const DriveJob& j) {
  DriveOptions o;
  o.checkpoint = j.checkpoint;
  o.lock_checkpoint = j.lock_checkpoint;
  o.progress = false;
  o.out_dir = j.tune ? rf.tune(j.who).string() : rf.drive(j.world, j.who, j.tuned).string();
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
    for (const auto& e : nlohmann::json::parse(files::read((out / "blocks" / block_file(a, b)).string())))
      episodes.push_back(driven_episode_from_json(e));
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
void add_drive(const std::shared_ptr<RunContext>& ctx, JobGraph& g, const DriveJob& j) {
  const int n = static_cast<int>(episode_seeds(ctx->config.drive).size());
  const int per = ctx->config.cluster.drive_episodes;
  auto key = [ctx, j] { return drive_key(job_config(ctx->loaded, ctx->folder, j), j, ctx->world_key); };
  auto world = [ctx, j]() -> const worldgen::World& { return find_world(ctx->worlds(), j.world, "experiment.drive_worlds"); };
  const std::string phase = j.tuned ? "tuned_drive" : "drive";
  if (per <= 0 || per >= n) {
    g.add({j.stage, phase, j.deps, key, [ctx, j, world] {
             DriveOptions o = drive_options(ctx->folder, j);
             o.on_episode = episode_log(j.stage);
             fs::remove_all(o.out_dir);  // a redone drive leaves no episodes of the last one
             drive(job_config(ctx->loaded, ctx->folder, j), world(), o);
           }});
    return;
  }
  std::vector<std::string> block_ids;
  std::vector<std::pair<int, int>> blocks;
  for (int a = 0; a < n; a += per) {
    const int b = std::min(n, a + per) - 1;
    blocks.push_back({a, b});
    block_ids.push_back(fmt::format("{}_ep{}-{}", j.stage, a, b));
    Job& added = g.add({block_ids.back(), phase, j.deps, [key, a, b] { return files::digest(key() + fmt::format(" {}-{}", a, b)); },
           [ctx, j, world, a, b, id = block_ids.back()] {
             DriveOptions o = drive_options(ctx->folder, j);
             o.on_episode = episode_log(id);
             nlohmann::json block = nlohmann::json::array();
             for (const auto& e : drive_episodes(job_config(ctx->loaded, ctx->folder, j), world(), o, a, b - a + 1))
               block.push_back(to_json(e));
             files::write_atomic((fs::path(o.out_dir) / "blocks" / block_file(a, b)).string(), block.dump() + "\n");
           }});
    added.covered_by = j.stage;  // a drive done in one piece before it was cut needs no blocks
  }
  g.add({j.stage, phase + "_merge", block_ids, key, [ctx, j, world, blocks] {
           merge_blocks(job_config(ctx->loaded, ctx->folder, j), world(), drive_options(ctx->folder, j), blocks);
         }});
}

}  // namespace

void add_drive_jobs(const std::shared_ptr<RunContext>& ctx, JobGraph& g) {
  const TcvaConfig& c = ctx->config;
  const RunFolder& rf = ctx->folder;
  const auto& ex = c.experiment;
  if (ex.drive_worlds.empty()) return;
  // every job, in order: references and models per world, then tune, then the tuned models per world
  const bool two_stage = c.plan.lock == plan::PlanLock::two_stage;
  const std::vector<std::string> drive_worlds = drive_world_names(c);
  // the job that trains a checkpoint of this run (none for another run's models)
  auto trainer = [&](const std::string& checkpoint) {
    const std::string id = "train_" + fs::path(checkpoint).parent_path().filename().string();
    return g.find(id) ? std::vector<std::string>{id} : std::vector<std::string>{};
  };
  auto model_job = [&](const Driver& d) {
    DriveJob j;
    j.who = d.who;
    j.policy = DrivePolicy::planner;
    j.lock = d.lock;
    j.checkpoint = (rf.model(d.type, d.seed, d.share) / "best").string();
    if (two_stage) j.lock_checkpoint = (rf.lock_model(ex, d.type, d.seed, d.share) / "best").string();
    j.deps = {"worldgen"};
    for (const auto& ckpt : {j.checkpoint, j.lock_checkpoint})
      if (!ckpt.empty())
        for (const auto& dep : trainer(ckpt)) j.deps.push_back(dep);
    return j;
  };
  // tuning: the main models only (the whole data, the first lock rule)
  auto tuned_too = [&](const Driver& d) { return d.share >= 1.0 && d.lock == ex.model_locks.front(); };
  auto add_models = [&](bool tuned) {
    for (const auto& world : drive_worlds)
      for (const Driver& d : model_drivers(ex)) {
        if (tuned && !tuned_too(d)) continue;
        DriveJob j = model_job(d);
        j.stage = fmt::format("drive_{}_{}{}", j.who, world, tuned ? "_tuned" : "");
        j.world = world;
        j.tuned = tuned;
        if (tuned) j.deps.push_back("tune_" + j.who);
        add_drive(ctx, g, j);
      }
  };
  for (const auto& world : drive_worlds)
    for (Reference r : ex.references) {
      const Driver d = reference_driver(r);
      const ReferencePolicy ref = reference_policy(r);
      DriveJob j;
      j.stage = fmt::format("drive_{}_{}", d.who, world);
      j.who = d.who;
      j.world = world;
      j.policy = ref.policy;
      j.lock = ref.lock;
      j.deps = {"worldgen"};
      add_drive(ctx, g, j);
    }
  add_models(false);
  if (ex.tune) {
    for (const Driver& d : model_drivers(ex)) {
      if (!tuned_too(d)) continue;
      DriveJob j = model_job(d);
      j.stage = "tune_" + j.who;
      j.tune = true;
      g.add({j.stage, "tune", j.deps, [ctx, j] { return drive_key(job_config(ctx->loaded, ctx->folder, j), j, ctx->world_key); },
             [ctx, j] {
               const TcvaConfig c = job_config(ctx->loaded, ctx->folder, j);
               DriveOptions o = drive_options(ctx->folder, j);
               o.on_episode = episode_log(j.stage, true);
               tune(c, find_world(ctx->worlds(), c.tune.world, "tune.world"), o);
             }});
    }
    add_models(true);
  }
}

}  // namespace tcva::pipelines
