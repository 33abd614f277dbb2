#include "widgets/vtk_view.h"

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <iostream>

#include "widgets/palette.h"

namespace parkmap {

namespace {
// Height of the 2D camera above the ground plane; far enough for any scene, clipping is reset
// from the visible props before every render.
constexpr double kCameraHeightM = 1000.0;
// A press that moves less than this (widget pixels) before release counts as a click.
constexpr double kClickSlopPx = 4.0;
// Renders within this time of a camera change are interactive (levels of detail allowed).
constexpr int kDefaultSettleMs = 250;
}  // namespace

void VtkView::install_default_surface_format() {
  // PLATFORM.md: VTK 9.1 needs a 3.2 core profile with a depth buffer, set before QApplication
  // so every view's context gets it.
  QSurfaceFormat fmt;
  fmt.setRenderableType(QSurfaceFormat::OpenGL);
  fmt.setVersion(3, 2);
  fmt.setProfile(QSurfaceFormat::CoreProfile);
  fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  fmt.setDepthBufferSize(24);
  fmt.setStencilBufferSize(8);
  fmt.setAlphaBufferSize(8);
  fmt.setSamples(0);
  QSurfaceFormat::setDefaultFormat(fmt);
}

VtkView::VtkView(QWidget* parent)
    : QWidget(parent),
      window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  // paintEvent covers every pixel with the rendered image.
  setAttribute(Qt::WA_OpaquePaintEvent);
  setAttribute(Qt::WA_NoSystemBackground);
  // The steps VTK's own Qt widget takes: the view owns the context; VTK renders into its own
  // framebuffer, which is read back after each render.
  window_->SetOwnContext(false);
  window_->SetReadyForRendering(false);
  window_->SetFrameBlitModeToNoBlit();
  window_->SetMultiSamples(0);
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkView::on_vtk_event);
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkView::on_vtk_event);
  window_->AddRenderer(renderer_);

  const QColor bg = palette::background();
  renderer_->SetBackground(bg.redF(), bg.greenF(), bg.blueF());
  renderer_->SetBackgroundAlpha(1.0);
  settle_timer_.setSingleShot(true);
  settle_timer_.setTimerType(Qt::PreciseTimer);
  settle_timer_.setInterval(kDefaultSettleMs);
  connect(&settle_timer_, &QTimer::timeout, this, [this] {
    interacting_ = false;
    request_render();
  });
  fit_world_rect({-10.0, -10.0}, {10.0, 10.0});
}

VtkView::~VtkView() {
  release_gl();
  window_->RemoveAllObservers();
}

void VtkView::release_gl() {
  if (!context_) return;
  if (window_->GetReadyForRendering() && context_->makeCurrent(surface_.get())) {
    window_->Finalize();
    context_->doneCurrent();
  }
  window_->SetReadyForRendering(false);
  context_.reset();
  surface_.reset();
}

bool VtkView::ensure_gl() {
  if (context_) return window_->GetReadyForRendering();
  surface_ = std::make_unique<QOffscreenSurface>();
  surface_->setFormat(QSurfaceFormat::defaultFormat());
  surface_->create();
  context_ = std::make_unique<QOpenGLContext>();
  context_->setFormat(QSurfaceFormat::defaultFormat());
  if (!context_->create() || !context_->makeCurrent(surface_.get())) {
    std::cerr << "VtkView: no OpenGL context\n";
    return false;
  }
  window_->GetState()->Reset();
  window_->SetReadyForRendering(true);
  window_->OpenGLInitContext();
  return true;
}

void VtkView::request_render() {
  image_stale_ = true;
  update();
}

vtkRenderer* VtkView::renderer() const { return renderer_; }
vtkGenericOpenGLRenderWindow* VtkView::render_window() const { return window_; }

void VtkView::on_vtk_event(vtkObject*, unsigned long event_id, void* call_data) {
  if (event_id == vtkCommand::WindowMakeCurrentEvent) {
    if (context_) context_->makeCurrent(surface_.get());
  } else if (event_id == vtkCommand::WindowIsCurrentEvent) {
    *static_cast<bool*>(call_data) = context_ && QOpenGLContext::currentContext() == context_.get();
  }
}

void VtkView::sync_render_window_size() const {
  const qreal dpr = devicePixelRatioF();
  const int w = std::max(1, static_cast<int>(std::lround(width() * dpr)));
  const int h = std::max(1, static_cast<int>(std::lround(height() * dpr)));
  const int* cur = window_->GetSize();
  if (cur[0] != w || cur[1] != h) window_->SetSize(w, h);
}

void VtkView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  image_stale_ = true;
}

void VtkView::set_interaction_settle_ms(int ms) { settle_timer_.setInterval(std::max(0, ms)); }

void VtkView::note_interaction() {
  interacting_ = settle_timer_.interval() > 0;
  settle_timer_.start();  // restarted by every change: fires once the camera has stopped
}

void VtkView::prepare_render(bool) {}

void VtkView::render_image() {
  image_stale_ = false;
  if (!ensure_gl() || !context_->makeCurrent(surface_.get())) return;
  prepare_render(interacting());
  sync_render_window_size();
  renderer_->ResetCameraClippingRange();
  const int* size = window_->GetSize();
  const int w = size[0], h = size[1];
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  window_->Render();
  // Read VTK's display framebuffer back: BGRA bytes are QImage's 32-bit 0xAARRGGBB on this
  // little-endian machine; OpenGL's rows run bottom up.
  if (image_.width() != w || image_.height() != h) image_ = QImage(w, h, QImage::Format_RGB32);
  state->PushReadFramebufferBinding();
  vtkOpenGLFramebufferObject* fbo = window_->GetDisplayFramebuffer();
  fbo->Bind(GL_READ_FRAMEBUFFER);
  fbo->ActivateReadBuffer(0);
  QOpenGLFunctions* f = context_->functions();
  f->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  f->glReadPixels(0, 0, w, h, GL_BGRA, GL_UNSIGNED_BYTE, image_.bits());
  state->PopReadFramebufferBinding();
  state->Pop();
  image_.mirror();
  // Opaque, whatever the translucent layers left in the alpha channel.
  for (int y = 0; y < h; ++y) {
    auto* row = reinterpret_cast<QRgb*>(image_.scanLine(y));
    for (int x = 0; x < w; ++x) row[x] |= 0xff000000u;
  }
  image_.setDevicePixelRatio(devicePixelRatioF());
}

void VtkView::paintEvent(QPaintEvent*) {
  if (image_stale_) render_image();
  QPainter p(this);
  if (image_.isNull()) {
    p.fillRect(rect(), palette::background());
    return;
  }
  p.drawImage(QPointF(0.0, 0.0), image_);
}

QImage VtkView::grabFramebuffer() {
  render_image();
  QImage out = image_;
  out.setDevicePixelRatio(1.0);
  return out;
}

void VtkView::fit_world_rect(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double margin) {
  vtkCamera* cam = renderer_->GetActiveCamera();
  const Eigen::Vector2d c = 0.5 * (lo + hi);
  const Eigen::Vector2d half = 0.5 * (hi - lo).cwiseAbs() * (1.0 + 2.0 * margin);
  const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(c.x(), c.y(), 0.0);
  cam->SetPosition(c.x(), c.y(), kCameraHeightM);
  cam->SetViewUp(0.0, 1.0, 0.0);
  // ParallelScale is half the viewport height in world units; fit whichever side binds.
  cam->SetParallelScale(std::max({half.y(), half.x() / std::max(aspect, 1e-6), 1e-3}));
  mode_ = CameraMode::kTopDown2D;
  request_render();
}

double VtkView::metres_per_pixel() const {
  return 2.0 * renderer_->GetActiveCamera()->GetParallelScale() / std::max(1, height());
}

void VtkView::set_camera_mode(CameraMode mode) {
  vtkCamera* cam = renderer_->GetActiveCamera();
  double fp[3];
  cam->GetFocalPoint(fp);
  cam->SetFocalPoint(fp[0], fp[1], 0.0);
  cam->SetPosition(fp[0], fp[1], kCameraHeightM);
  cam->SetViewUp(0.0, 1.0, 0.0);
  if (mode == CameraMode::kOrbit3D) {
    // Look from the south at 40 degrees above the ground.
    cam->Elevation(-50.0);
    cam->OrthogonalizeViewUp();
  }
  mode_ = mode;
  request_render();
}

void VtkView::pan_pixels(QPointF delta) {
  const QPointF anchor(0.5 * width(), 0.5 * height());
  const auto a = world_at(anchor);
  const auto b = world_at(anchor + delta);
  if (!a || !b) return;
  vtkCamera* cam = renderer_->GetActiveCamera();
  const Eigen::Vector2d shift = *a - *b;
  double fp[3], pos[3];
  cam->GetFocalPoint(fp);
  cam->GetPosition(pos);
  cam->SetFocalPoint(fp[0] + shift.x(), fp[1] + shift.y(), fp[2]);
  cam->SetPosition(pos[0] + shift.x(), pos[1] + shift.y(), pos[2]);
  note_interaction();
  request_render();
}

void VtkView::zoom_at(QPointF anchor, double factor) {
  if (!(factor > 0.0)) return;
  vtkCamera* cam = renderer_->GetActiveCamera();
  const auto before = world_at(anchor);
  cam->SetParallelScale(std::clamp(cam->GetParallelScale() / factor, 1e-3, 1e5));
  const auto after = world_at(anchor);
  if (before && after) {
    // Keep the world point under the cursor where it was.
    const Eigen::Vector2d shift = *before - *after;
    double fp[3], pos[3];
    cam->GetFocalPoint(fp);
    cam->GetPosition(pos);
    cam->SetFocalPoint(fp[0] + shift.x(), fp[1] + shift.y(), fp[2]);
    cam->SetPosition(pos[0] + shift.x(), pos[1] + shift.y(), pos[2]);
  }
  note_interaction();
  request_render();
}

void VtkView::rotate_view_deg(double degrees) {
  renderer_->GetActiveCamera()->Roll(degrees);
  note_interaction();
  request_render();
}

std::optional<Eigen::Vector2d> VtkView::world_at(QPointF widget_pos) const {
  sync_render_window_size();
  const qreal dpr = devicePixelRatioF();
  const double dx = widget_pos.x() * dpr;
  const double dy = (height() - widget_pos.y()) * dpr;
  // Unproject the display point at the near and far planes and intersect that ray with z = 0.
  Eigen::Vector3d p[2];
  for (int i = 0; i < 2; ++i) {
    renderer_->SetDisplayPoint(dx, dy, static_cast<double>(i));
    renderer_->DisplayToWorld();
    const double* w = renderer_->GetWorldPoint();
    if (std::abs(w[3]) < 1e-12) return std::nullopt;
    p[i] = Eigen::Vector3d(w[0], w[1], w[2]) / w[3];
  }
  const Eigen::Vector3d dir = p[1] - p[0];
  if (std::abs(dir.z()) < 1e-12) return std::nullopt;
  const double t = -p[0].z() / dir.z();
  const Eigen::Vector3d hit = p[0] + t * dir;
  return Eigen::Vector2d(hit.x(), hit.y());
}

QPointF VtkView::widget_pos_of(const Eigen::Vector2d& world, double z) const {
  sync_render_window_size();
  renderer_->SetWorldPoint(world.x(), world.y(), z, 1.0);
  renderer_->WorldToDisplay();
  const double* d = renderer_->GetDisplayPoint();
  const qreal dpr = devicePixelRatioF();
  return {d[0] / dpr, height() - d[1] / dpr};
}

void VtkView::mousePressEvent(QMouseEvent* event) {
  if (drag_button_ == Qt::NoButton) {
    drag_button_ = event->button();
    press_pos_ = last_pos_ = event->position();
    dragged_ = false;
  }
  event->accept();
}

void VtkView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (const auto w = world_at(pos)) emit cursor_world_moved(w->x(), w->y());
  if (drag_button_ == Qt::NoButton) return;
  if ((pos - press_pos_).manhattanLength() > kClickSlopPx) dragged_ = true;
  const QPointF d = pos - last_pos_;
  last_pos_ = pos;
  vtkCamera* cam = renderer_->GetActiveCamera();
  const bool orbit = mode_ == CameraMode::kOrbit3D;
  if (drag_button_ == Qt::MiddleButton || (drag_button_ == Qt::LeftButton && !orbit)) {
    pan_pixels(d);
  } else if (drag_button_ == Qt::LeftButton && orbit) {
    cam->Azimuth(-0.4 * d.x());
    cam->Elevation(0.4 * d.y());
    cam->OrthogonalizeViewUp();
    note_interaction();
    request_render();
  } else if (drag_button_ == Qt::RightButton) {
    rotate_view_deg(0.5 * d.x());
  }
  event->accept();
}

void VtkView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != drag_button_) return;
  if (!dragged_) {
    if (const auto w = world_at(event->position())) {
      emit world_clicked(w->x(), w->y(), event->modifiers());
    }
  }
  drag_button_ = Qt::NoButton;
  event->accept();
}

void VtkView::wheelEvent(QWheelEvent* event) {
  // One notch (120 units) zooms by about 20 %.
  zoom_at(event->position(), std::pow(1.2, event->angleDelta().y() / 120.0));
  event->accept();
}

}  // namespace parkmap
