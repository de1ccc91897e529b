#include "tools/check/rendered_images.h"

#include <algorithm>
#include <thread>

#include "mmvo/io/frame_files.h"
#include "mmvo/io/image.h"
#include "sim/dataset/simulate.h"

namespace mmvo_check {
namespace {

int Threads(int threads) {
  return threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

RenderedImages::RenderedImages(const sim::Scenario& scenario, std::filesystem::path dataset,
                               int frames, int threads)
    : source_(scenario, /*render=*/true),
      instance_folder_(std::move(dataset) / "gt" / "instance_0"),
      frame_count_(frames < 0 ? sim::FrameCount(scenario)
                              : std::min(frames, sim::FrameCount(scenario))),
      arena_(Threads(threads)) {
  std::filesystem::create_directories(instance_folder_);
}

RenderedImages::~RenderedImages() noexcept {
  // A frame still rendering refers to this object.
  try {
    arena_.execute([&] { group_.wait(); });
  } catch (...) {
  }
}

mmvo::ImageSize RenderedImages::size() const {
  const mmvo::StereoRig rig = source_.rig();
  return {rig.left.width, rig.left.height};
}

sim::StereoFrame RenderedImages::RenderAndMask(int frame) {
  sim::StereoFrame rendered = source_.Render(frame);
  mmvo::WritePng(instance_folder_ / mmvo::FrameFileName(frame, ".png"), rendered.instance);
  return rendered;
}

void RenderedImages::Prefetch(int frame) {
  if (frame >= frame_count_) return;
  pending_frame_ = frame;
  arena_.execute([&] { group_.run([this, frame] { pending_ = RenderAndMask(frame); }); });
}

void RenderedImages::Load(int frame, mmvo::Image8* left, mmvo::Image8* right) {
  if (frame < 0 || frame >= frame_count_) {
    throw std::out_of_range("RenderedImages: frame " + std::to_string(frame) +
                            " is not one of the " + std::to_string(frame_count_) + " it renders");
  }
  std::optional<sim::StereoFrame> rendered;
  if (pending_frame_ >= 0) {
    arena_.execute([&] { group_.wait(); });  // rethrows what the rendering threw
    if (pending_frame_ == frame) rendered = std::move(pending_);
    pending_.reset();
    pending_frame_ = -1;
  }
  if (!rendered) arena_.execute([&] { rendered = RenderAndMask(frame); });
  ++frames_rendered_;
  *left = std::move(rendered->left);
  *right = std::move(rendered->right);
  Prefetch(frame + 1);
}

}  // namespace mmvo_check
