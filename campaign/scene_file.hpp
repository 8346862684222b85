#pragma once
// Scene files: a document (YAML or JSON) turned into a validated solver::SceneSpec.
//
//   scene: zero_gravity_droplet      # required, a registered scene
//   droplet_radius_h: 6
//   fluid: {s_ff: 0.05}              # nested mappings flatten into dotted keys: "fluid.s_ff"
//
// Every key is checked against the scene's declarations (solver::scene_parameters), and all
// problems of a file are reported at once, each pointing at the line (YAML) or JSON Pointer
// of the offending key.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "campaign/document.hpp"
#include "solver/simulation.hpp"

namespace fracsph::campaign {

// Validates DOC as a scene file and returns the scene with the values given in the file
// (not the defaults: those belong to the solver and may change with it). Top-level keys in
// IGNORE_TOP_LEVEL belong to another layer (a study's "study", "grid", "fit") and are skipped.
// Throws InputError with one message per problem.
solver::SceneSpec scene_spec_from_document(const Document& doc,
                                           const std::vector<std::string>& ignore_top_level = {});

// Values of file keys (solver::ParamType::File) given as relative paths are taken relative to
// the directory of the document that gives them (DOCUMENT_PATH; "" leaves them to the working
// directory) and made absolute, so a study finds its height maps wherever it is run from, and a
// second pass changes nothing. (A job's identity holds the file's content, not its path:
// job_canonical_text.)
void resolve_file_paths(const std::string& scene, std::map<std::string, solver::ParamValue>& values,
                        const std::string& document_path);

// load_document(path) followed by scene_spec_from_document, its file keys resolved against PATH.
solver::SceneSpec load_scene_file(const std::string& path);

// A run whose stop.end_time is not past the end of its scene's set-up (relax.time, and the
// ramp.* times and the shortest settling, min(settle.window, settle.max_time), of a drop on a
// wall) measures nothing after the set-up (a zero-gravity drop
// reported sigma from one damped sample, with standard error 0): the message for key
// 'stop.end_time' (naming the keys and the bound), or nothing if the run is long enough.
// RESOLVED holds every key of the scene (solver::resolve_params succeeded).
std::optional<std::string> end_time_before_setup(const std::string& scene, const solver::Params& resolved);

// The scenes a user may name: every registered scene but the test-only ones (test_fast,
// test_fault: still runnable, for the campaign engine's own tests, but not listed by
// `fracsph scenes`, in error messages or in the study schema).
std::vector<std::string> public_scene_names();

// The candidate closest to NAME by edit distance (insertions, deletions, substitutions,
// transpositions of neighbours), if
// within max(2, |NAME|/5) (1 for names under 4 characters); "" otherwise. For "did you mean ...?" suggestions.
std::string closest_name(const std::vector<std::string>& candidates, const std::string& name);
// " (did you mean 'X'?)" for the closest candidate, or "".
std::string did_you_mean(const std::vector<std::string>& candidates, const std::string& name);

// "fluid.s_ff" -> "/fluid/s_ff": where a dotted key lives when written as nested mappings.
std::string json_pointer_of_key(const std::string& dotted_key);

}  // namespace fracsph::campaign
