#include "campaign/campaign.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>
#include <variant>

#include "campaign/campaign_dir.hpp"
#include "campaign/exit_codes.hpp"
#include "campaign/result_files.hpp"
#include "campaign/slurm.hpp"
#include "campaign/store.hpp"
#include "campaign/store_transfer.hpp"
#include "campaign/study.hpp"
#include "campaign/worker_pool.hpp"
#include "solver/simulation.hpp"
#include "solver/version.hpp"

namespace fs = std::filesystem;

namespace fracsph::campaign {

namespace {

// Moves an old campaign aside (for --new) into DIR/previous-<time>/.
void move_aside(const std::string& dir) {
  const std::string stamp = iso_time(unix_now());
  fs::path dest = fs::path(dir) / ("previous-" + stamp);
  for (int i = 1; fs::exists(dest); ++i) dest = fs::path(dir) / ("previous-" + stamp + "-" + std::to_string(i));
  fs::create_directories(dest);
  for (const char* n : {"campaign.db", "campaign.db-wal", "campaign.db-shm", "study.yaml", "study.json", "results",
                        "checkpoints", "logs", "stages", "snapshots"}) {
    const fs::path p = fs::path(dir) / n;
    if (fs::exists(p)) fs::rename(p, dest / n);
  }
}

int workers_default() {
  const unsigned n = std::thread::hardware_concurrency();
  return n ? static_cast<int>(n) : 1;
}

// Workers × threads beyond the cores: OpenMP threads then spin at their barriers against each
// other's processes, and small drops slow down several-fold (measured on 2 cores: the sessile-drop
// tests of tests/physics, two at a time, took 3–4× as long with 2 threads each as with 1).
// Results stay the same; only time is lost.
void warn_if_oversubscribed(const Study& study, int workers, bool quiet) {
  const unsigned cores = std::thread::hardware_concurrency();
  double threads = 1;
  for (const auto& j : study.jobs)
    if (const auto it = j.spec.values.find("threads"); it != j.spec.values.end())
      if (const double* v = std::get_if<double>(&it->second)) threads = std::max(threads, *v);
  if (!quiet && cores > 0 && workers * threads > cores)
    std::fprintf(stderr,
                 "fracsph: warning: %d workers x %g threads per job > %u cores: jobs will compete for cores "
                 "(use -j %d, or threads: 1 with -j %u)\n",
                 workers, threads, cores, std::max(1, static_cast<int>(cores / threads)), cores);
}

}  // namespace

int run_campaign(const RunArgs& a) {
  CampaignTarget t;
  try {
    t = resolve_campaign_target(a.target, a.dir, a.allow_large);
  } catch (const InputError& e) {
    std::cerr << "fracsph: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const Study& study = t.study;
  const std::string& study_path = t.study_path;
  const std::string& dir = t.dir;
  const std::string db_path = (fs::path(dir) / kCampaignDbName).string();
  if (!import_sources_ok(a.imports)) return kExitBadInput;  // before anything is written

  try {
    bool existing = fs::exists(db_path);
    // The directory exists when a campaign is in it; the lock is taken before the comparison
    // and held from --new's move aside to the end of the run (no moment without it).
    fs::create_directories(dir);
    CoordinatorLock lock(dir);
    if (existing) {
      std::string refusal;  // compared with the campaign in DIR before anything is written
      {
        // Read-write, under the lock: opening completes the schema of a campaign.db whose
        // coordinator was killed between creating the file and committing its tables (kill -9
        // at a random moment hit that window: "no such table: studies" on resume). Such a
        // database is an empty campaign; the schema is not data, so nothing stored changes.
        Store old(db_path);
        refusal = study_refusal(old, study, dir);
      }
      if (!refusal.empty() && !a.fresh) {
        std::cerr << "fracsph: error: " << study_path << ": changed study: " << refusal
                  << "; run with --new to start a new campaign in " << dir
                  << " (the old one is kept in a previous-* folder) or use another --dir\n";
        return kExitBadInput;
      }
      if (a.fresh) {
        move_aside(dir);
        existing = false;
      }
    }
    Store store(db_path);
    if (!t.target_is_dir) {
      write_file_atomically((fs::path(dir) / study_copy_name(study_path)).string(), study.text);
      write_file_atomically((fs::path(dir) / kStudySourceName).string(),
                            fs::absolute(study_path).parent_path().lexically_normal().string() + "\n");
    }
    store.add_study_version(study);
    const std::size_t added = store.insert_jobs(study);
    store.set_meta("physics_version", std::to_string(physics_version));
    PoolOptions po;
    po.dir = dir;
    po.workers = a.workers > 0 ? a.workers : workers_default();
    po.retries = a.retries;
    po.job_timeout = a.job_timeout;
    po.job_memory_mb = a.job_memory_mb;
    po.checkpoint_every = a.checkpoint_every;
    po.quiet = a.quiet;
    store.set_meta("workers", std::to_string(po.workers));
    warn_if_oversubscribed(study, po.workers, a.quiet);
    recover(store, po);
    if (!import_all(store, dir, a.imports)) return kExitBadInput;
    const Counts c = store.counts();
    if (!a.quiet)
      std::fprintf(
          stderr, "%s %s in %s: %zu jobs (%zu new), %lld done, %lld to run, %d workers\n",
          existing ? "resuming" : "starting", study.name.c_str(), dir.c_str(), study.jobs.size(), added,
          static_cast<long long>(c.by_state.at("done")),
          static_cast<long long>(c.by_state.at("pending") + c.by_state.at("running") - store.unneeded_setups()),
          po.workers);
    return run_pool(store, po);
  } catch (const std::exception& e) {
    std::cerr << "fracsph: error: " << e.what() << "\n";
    return kExitFailed;
  }
}

int campaign_status(const std::string& dir, bool as_json) {
  const std::string db_path = (fs::path(dir) / kCampaignDbName).string();
  if (!fs::exists(db_path)) {
    std::cerr << "fracsph: error: " << dir << " is not a campaign directory (no " << kCampaignDbName << ")\n";
    return kExitBadInput;
  }
  try {
    Store store(db_path, true);
    const Counts c = store.counts();
    const double mean = store.mean_wall_seconds();
    int workers = 1;
    if (auto w = store.meta("workers")) workers = std::max(1, std::stoi(*w));
    const double left = store.estimated_seconds_left();
    const double eta = left >= 0 ? left / workers : -1;
    std::vector<JobRow> failed = store.jobs_in_state("failed");
    const auto rec = store.latest_study();
    if (as_json) {
      nlohmann::json j;
      j["study"] = rec ? rec->name : "";
      j["total"] = c.total;
      j["states"] = c.by_state;
      j["mean_job_seconds"] = mean;
      j["mean_job_seconds_by_stage"] = store.mean_wall_seconds_by_stage();
      j["imported"] = store.imported_jobs();
      j["unneeded_setups"] = store.unneeded_setups();
      j["eta_seconds"] = eta >= 0 ? nlohmann::json(eta) : nlohmann::json(nullptr);
      j["failures"] = nlohmann::json::array();
      for (const auto& f : failed)
        j["failures"].push_back({{"job", f.id}, {"params", f.params}, {"attempts", f.attempts}, {"reason", f.reason}});
      if (const StageSummary st = store.stage_summary(); st.setups > 0)
        j["stages"] = {{"setups", st.setups},
                       {"setups_by_state", st.setups_by_state},
                       {"dependants", st.dependants},
                       {"started_from_setup", st.started_from_setup},
                       {"simulated_time_saved", st.saved_time},
                       {"simulated_time_unstaged", st.run_time}};
      if (auto sl = slurm::status_json(store)) j["slurm"] = *sl;
      std::cout << j.dump(2) << "\n";
      return kExitOk;
    }
    const StageSummary stages = store.stage_summary();
    std::cout << "study " << (rec ? rec->name : "?") << " in " << dir << ": " << c.total << " jobs";
    if (stages.setups > 0)
      std::cout << " (" << c.total - stages.setups << " runs and " << stages.setups << " set-up jobs)";
    std::cout << "\n";
    for (const auto& [s, n] : c.by_state) std::cout << "  " << s << ": " << n << "\n";
    if (mean > 0) {
      const auto by_stage = store.mean_wall_seconds_by_stage();
      if (stages.setups > 0 && by_stage.count("run") && by_stage.count("setup"))
        std::cout << "  mean job time: " << by_stage.at("run") << " s per run, " << by_stage.at("setup")
                  << " s per set-up";
      else
        std::cout << "  mean job time: " << mean << " s";
      if (eta >= 0) std::cout << ", ETA " << static_cast<long>(eta) << " s with " << workers << " workers";
      std::cout << "\n";
    }
    if (stages.setups > 0) std::cout << "  " << describe(stages) << "\n";
    if (const std::int64_t n = store.unneeded_setups(); n > 0)
      std::cout
          << "  " << n
          << " pending set-ups no run still to run needs: not run (a run put back to pending needs its set-up again)\n";
    if (const std::int64_t n = store.imported_jobs(); n > 0)
      std::cout << "  imported: " << n << " finished jobs taken from other stores (fracsph show JOB names the store)\n";
    if (!failed.empty()) std::cout << "failures:\n";
    for (const auto& f : failed)
      std::cout << "  " << f.id.substr(0, 12) << " " << f.params.dump() << " (" << f.attempts
                << " attempts): " << f.reason << "\n";
    if (auto sl = slurm::status_json(store)) slurm::print_status(*sl, dir, std::cout);
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "fracsph: error: " << e.what() << "\n";
    return kExitFailed;
  }
}

nlohmann::json study_schema() {
  using nlohmann::json;
  json axis_value = {{"type", json::array({"number", "boolean", "string"})}};
  json range = {
      {"type", "object"},
      {"additionalProperties", false},
      {"required", json::array({"from", "to"})},
      {"properties",
       {{"from", {{"type", "number"}}},
        {"to", {{"type", "number"}}},
        {"count", {{"type", "integer"}, {"minimum", 1}}},
        {"step", {{"type", "number"}}}}},
      {"oneOf", json::array({{{"required", json::array({"count"})}}, {{"required", json::array({"step"})}}})}};
  json axis = {{"oneOf", json::array({{{"type", "array"}, {"minItems", 1}, {"items", axis_value}}, range})},
               {"description", "a list of values, a range {from, to, count} or {from, to, step} (ends included)"}};
  json scenes = json::array();
  json names = json::array();
  for (const auto& name : solver::scene_names()) {
    if (name.rfind("test_", 0) == 0) continue;  // test-only scenes are not published
    names.push_back(name);
    json props = {
        {"scene", {{"const", name}}},
        {"study", {{"type", "string"}, {"pattern", "^[A-Za-z0-9_][A-Za-z0-9_.-]{0,99}$"}}},
        {"series_points", {{"type", "integer"}, {"minimum", 2}, {"maximum", 100000}, {"default", 200}}},
        {"share_setup",
         {{"type", "boolean"},
          {"default", true},
          {"description", "jobs with the same set-up start from one shared set-up job (bit-identical)"}}},
        {"fit",
         {{"type", "object"},
          {"additionalProperties", false},
          {"properties",
           {{"law", {{"enum", {"ca_vs_bo_sin_alpha"}}}},
            {"group_by",
             {{"oneOf",
               {{{"type", "string"}},
                {{"type", "array"}, {"items", {{"type", "string"}}}, {"minItems", 1}, {"maxItems", 3}}}},
              {"default", "wall.s_fs"},
              {"description", "one fit per distinct value of this key (or of these keys; case = the case name)"}}}}}}},
        {"exclude",
         {{"type", "object"},
          {"additionalProperties", false},
          {"properties",
           {{"min_capillary_number", {{"type", "number"}, {"minimum", 0}, {"maximum", 1}, {"default", 1e-6}}},
            {"max_film_fraction", {{"type", "number"}, {"minimum", 0}, {"maximum", 1}, {"default", 0.1}}},
            {"require_steady", {{"type", "boolean"}, {"default", true}}},
            {"max_terminal_mach", {{"type", "number"}, {"minimum", 0}, {"maximum", 1}, {"default", 0.1}}},
            {"require_settled", {{"type", "boolean"}, {"default", true}}}}}}},
        {"convergence",
         {{"type", "object"},
          {"additionalProperties", false},
          {"required", {"quantity", "axis"}},
          {"properties",
           {{"quantity", {{"type", "string"}}},
            {"axis", {{"type", "string"}}},
            {"finest", {{"enum", {"max", "min"}}, {"default", "max"}}}}}}},
        {"cases",
         {{"type", "array"},
          {"minItems", 1},
          {"description", "explicit points: scene keys (dotted or nested), an optional name and the verdict to expect"},
          {"items",
           {{"type", "object"},
            {"properties",
             {{"name", {{"type", "string"}}},
              {"expect",
               {{"type", "object"},
                {"additionalProperties", false},
                {"properties",
                 {{"status", {{"enum", {"ok", "unstable", "failed"}}}},
                  {"dt_limit", {{"enum", {"sound_speed", "viscous", "acceleration", "fixed"}}}},
                  {"guard",
                   {{"enum", {"density", "position", "velocity", "acceleration", "domain", "time_step"}}}}}}}}}}}}}}};
    json grid_props = json::object();
    for (const auto& d : solver::scene_parameters(name)) {
      json p;
      switch (d.type) {
        case solver::ParamType::Real:
          p = {{"type", "number"}, {"minimum", d.min}, {"maximum", d.max}, {"default", d.default_number}};
          break;
        case solver::ParamType::Integer:
          p = {{"type", "integer"}, {"minimum", d.min}, {"maximum", d.max}, {"default", d.default_number}};
          break;
        case solver::ParamType::Boolean:
          p = {{"type", "boolean"}, {"default", d.default_number != 0}};
          break;
        case solver::ParamType::Choice:
          p = {{"enum", d.choices}, {"default", d.default_choice}};
          break;
        case solver::ParamType::File:
          p = {{"type", "string"}, {"default", d.default_choice}};
          break;
      }
      p["description"] = d.doc;
      // A dotted key may be written dotted or as nested mappings; the schema lists the dotted form.
      props[d.key] = p;
      grid_props[d.key] = axis;
    }
    grid_props["zip"] = {
        {"description",
         "axes that vary together: a mapping (or list of mappings) of axis to values, all of equal length"},
        {"oneOf", json::array({{{"type", "object"}}, {{"type", "array"}, {"items", {{"type", "object"}}}}})}};
    props["grid"] = {
        {"type", "object"}, {"minProperties", 1}, {"additionalProperties", false}, {"properties", grid_props}};
    scenes.push_back({{"if", {{"properties", {{"scene", {{"const", name}}}}}}}, {"then", {{"properties", props}}}});
  }
  return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
          {"$id", "https://fracsph.invalid/studies/study.schema.json"},
          {"title", "fracsph study file"},
          {"description",
           "A scene file (scene + its keys, dotted or nested) plus study, grid and/or cases, and optional "
           "series_points, fit, exclude, convergence. Generated by `fracsph schema` from the scene declarations."},
          {"type", "object"},
          {"required", json::array({"study", "scene"})},
          {"anyOf", json::array({{{"required", json::array({"grid"})}}, {{"required", json::array({"cases"})}}})},
          {"properties", {{"scene", {{"enum", names}}}}},
          {"allOf", scenes}};
}

}  // namespace fracsph::campaign
