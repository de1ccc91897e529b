// The renderer's frames as a run's images (`mmvo check` streamed): each frame is rendered in
// this process, the next one while the pipeline works on the current one, and handed to the
// pipeline as it is; no image is written or decoded. The judge still reads the instance masks
// from the dataset folder: each frame's is written under gt/instance_0/ as it is rendered.
// This glue sits above the simulator and the pipeline, which never sees the simulator.
#pragma once

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <filesystem>
#include <optional>

#include "mmvo/pipeline/stereo_sequence.h"
#include "sim/scenario/scenario.h"
#include "sim/source/frame_source.h"

namespace mmvo_check {

class RenderedImages : public mmvo::StereoImages {
 public:
  // `dataset`: the folder whose gt/instance_0/ receives the masks (made here); `frames`: the
  // first this many frames (-1: all; no mask beyond them is written); `threads`: renderer
  // threads (0: all cores). Throws sim::ScenarioError for a scenario that does not simulate.
  RenderedImages(const sim::Scenario& scenario, std::filesystem::path dataset, int frames,
                 int threads);
  ~RenderedImages() noexcept override;
  RenderedImages(const RenderedImages&) = delete;
  RenderedImages& operator=(const RenderedImages&) = delete;

  void Load(int frame, mmvo::Image8* left, mmvo::Image8* right) override;
  mmvo::ImageSize size() const;
  int frames_rendered() const { return frames_rendered_; }

 private:
  // Renders `frame` and writes its mask (run in the arena).
  sim::StereoFrame RenderAndMask(int frame);
  // Starts rendering `frame` in the background.
  void Prefetch(int frame);

  sim::FrameSource source_;
  std::filesystem::path instance_folder_;
  int frame_count_ = 0;
  tbb::task_arena arena_;
  tbb::task_group group_;
  int pending_frame_ = -1;  // the frame being rendered in the background (-1: none)
  std::optional<sim::StereoFrame> pending_;
  int frames_rendered_ = 0;
};

}  // namespace mmvo_check
