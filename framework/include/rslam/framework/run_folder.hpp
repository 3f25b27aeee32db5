// Output folders of `rslam run`, `rslam sim` and the runs of `rslam train` / `rslam bench`: one
// folder holds one run, never the files of two (issue #13, "reused --out").
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace rslam {

// The folder cannot be used (cannot be created, holds another run, --overwrite refused). The
// message names the folder, what was expected and what is there.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct OutputFolderRules {
  std::string what = "run folder";  // how messages name it
  // --overwrite empties only a folder holding one of these (what the command itself writes), so
  // a mistyped --out never wipes unrelated data.
  std::vector<std::string> markers = {"metrics.json", "config.resolved.yaml"};
  std::string flag = "--overwrite";  // named in the refusal
};

// Makes `dir` ready to receive one run: created when missing; when it already holds entries it is
// refused, unless `overwrite`, which empties it (every entry inside it, symbolic links removed, not
// followed) after checking it is not '/', the home folder, the working folder or one of their
// parents, and that it holds one of `rules.markers`. A file this process's standard output or error
// is redirected into (`rslam bench` sends a job's output to job.log in the job's folder) is not
// counted and not removed. Returns the absolute, normalised path; throws OutputFolderError.
std::string prepareOutputFolder(const std::string& dir, bool overwrite, const OutputFolderRules& rules = {});

// "SIGINT", "SIGTERM", "SIGHUP", or "signal <n>".
std::string signalName(int signal);

}  // namespace rslam
