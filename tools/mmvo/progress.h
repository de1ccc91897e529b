// Progress for long work: a bar with rate and ETA on a terminal, plain lines otherwise (logs).
#pragma once

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace mmvo_cli {

class Progress {
 public:
  Progress(std::string what, std::FILE* out = stderr, std::string unit = "frames");
  // Reports `done` of `total` units; cheap to call every unit.
  void Update(int done, int total);
  void Finish();

 private:
  std::string what_, unit_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_print_;
  int last_percent_ = -1;
};

// Progress of a sequence of named tasks (a library reports task, unit, done, total): a new
// Progress whenever the task changes, finished when it is done.
class TaskProgress {
 public:
  void Update(const std::string& task, const std::string& unit, int done, int total);
  ~TaskProgress();

 private:
  std::string task_;
  std::unique_ptr<Progress> current_;
};

}  // namespace mmvo_cli
