#include "tools/mmvo/progress.h"

#include <unistd.h>

namespace mmvo_cli {

using Clock = std::chrono::steady_clock;

Progress::Progress(std::string what, std::FILE* out, std::string unit)
    : what_(std::move(what)),
      unit_(std::move(unit)),
      out_(out),
      terminal_(isatty(fileno(out))),
      start_(Clock::now()),
      last_print_(start_) {}

void Progress::Update(int done, int total) {
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double eta = rate > 0 ? (total - done) / rate : 0;
  const int percent = total > 0 ? done * 100 / total : 100;
  if (terminal_) {
    if (done != total && now - last_print_ < std::chrono::milliseconds(100)) return;
    last_print_ = now;
    constexpr int kWidth = 30;
    const int filled = total > 0 ? done * kWidth / total : kWidth;
    std::fprintf(out_, "\r%s [%-*s] %d/%d  %.1f %s/s  ETA %.0f s ", what_.c_str(), kWidth,
                 std::string(filled, '#').c_str(), done, total, rate, unit_.c_str(), eta);
  } else if (percent / 10 != last_percent_ / 10 || done == total) {
    std::fprintf(out_, "%s: %d/%d %s (%d%%), %.1f %s/s, ETA %.0f s\n", what_.c_str(), done, total,
                 unit_.c_str(), percent, rate, unit_.c_str(), eta);
  }
  last_percent_ = percent;
  std::fflush(out_);
}

void Progress::Finish() {
  if (terminal_) std::fprintf(out_, "\n");
}

void TaskProgress::Update(const std::string& task, const std::string& unit, int done, int total) {
  if (!current_ || task != task_) {
    if (current_) current_->Finish();
    current_ = std::make_unique<Progress>(task, stderr, unit);
    task_ = task;
  }
  current_->Update(done, total);
  if (done >= total) {
    current_->Finish();
    current_.reset();
  }
}

TaskProgress::~TaskProgress() {
  if (current_) current_->Finish();
}

}  // namespace mmvo_cli
