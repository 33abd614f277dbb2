#include "app/studio/frame_marks.h"

namespace parkmap::studio {

void FrameMarks::show(PlaybackBar& bar, const StudioFrame& frame) {
  const Frame* f = frame.pipeline.get();
  if (!f || !f->rejected_links || f->rejected_links.get() == shown_) return;
  shown_ = f->rejected_links.get();
  bar.set_marks(std::vector<int>(f->rejected_links->begin(), f->rejected_links->end()));
}

}  // namespace parkmap::studio
