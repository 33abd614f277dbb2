#pragma once
// VtkView: a Qt 6 widget that hosts a VTK 9 render window. VTK's own Qt module is built against
// Qt 5 here and must never be linked. A vtkGenericOpenGLRenderWindow renders into its own
// framebuffer in an OpenGL context of the view's own (on an offscreen surface); the pixels are
// read back into an image that paintEvent draws. The view is a plain raster widget on purpose
// (issue 8): a QOpenGLWidget makes Qt compose the whole top-level window through OpenGL on every
// update of any widget in it (the window's backing store copied twice and uploaded as a
// texture, the composition drawn and swapped), which under Xvfb's software OpenGL cost more
// than the VTK render itself; a raster window flushes only the dirty regions.
//
// Camera: top-down 2D by default (world x right, y up, z towards the viewer; parallel
// projection). Left drag pans, the wheel zooms about the cursor, right drag rotates the view
// in the ground plane. In 3D mode left drag orbits, the wheel zooms, middle drag pans.
// GUI thread only.
#include <vtkSmartPointer.h>
#include <Eigen/Core>
#include <QImage>
#include <QPointF>
#include <QTimer>
#include <QWidget>
#include <memory>
#include <optional>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;
class vtkObject;
class QOffscreenSurface;
class QOpenGLContext;

namespace parkmap {

class VtkView : public QWidget {
  Q_OBJECT

 public:
  enum class CameraMode { kTopDown2D, kOrbit3D };

  // Sets the default QSurfaceFormat VTK needs (OpenGL 3.2 core, depth 24). Call once before
  // constructing the QApplication.
  static void install_default_surface_format();

  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  vtkRenderer* renderer() const;
  vtkGenericOpenGLRenderWindow* render_window() const;

  // Frames the world rectangle [lo, hi] (metres) top-down with `margin` (fraction) around it.
  void fit_world_rect(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double margin = 0.05);
  // World metres per widget logical pixel at the focal plane.
  double metres_per_pixel() const;

  void set_camera_mode(CameraMode mode);
  CameraMode camera_mode() const { return mode_; }

  // Moves the content by a widget-pixel offset (as a drag does); zooms by `factor` (> 1 zooms in)
  // keeping the world point under `anchor` (widget pixels) fixed; rotates the view in the ground
  // plane. These are what the mouse does, exposed for tests and keyboard shortcuts.
  void pan_pixels(QPointF delta);
  void zoom_at(QPointF anchor, double factor);
  void rotate_view_deg(double degrees);

  // The point of the ground plane z = 0 under a widget position (logical pixels, origin top
  // left), or nullopt when the view ray is parallel to the ground (3D mode, at the horizon).
  std::optional<Eigen::Vector2d> world_at(QPointF widget_pos) const;
  // Where the world point (x, y, z) projects, in widget logical pixels (origin top left).
  QPointF widget_pos_of(const Eigen::Vector2d& world, double z = 0.0) const;

  // Schedules a redraw: VTK renders at the next paint, never synchronously.
  void request_render();
  // Renders now and returns the view's pixels (device pixels, opaque).
  QImage grabFramebuffer();

  // Interaction (issue 8): a camera change (pan, zoom, rotation, orbit) makes the renders of
  // the next `settle_ms` interactive; a subclass may draw cheap levels of detail in them
  // (prepare_render). When the camera has not moved for that long, one more render at full
  // detail follows by itself.
  bool interacting() const { return interacting_; }
  void set_interaction_settle_ms(int ms);
  int interaction_settle_ms() const { return settle_timer_.interval(); }

 signals:
  // The ground-plane point under the mouse (for the status-bar readout).
  void cursor_world_moved(double x_m, double y_m);
  // A click without drag on the ground plane (measure tool, hover picking).
  void world_clicked(double x_m, double y_m, Qt::KeyboardModifiers modifiers);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  // Called at the start of every render, with interacting().
  virtual void prepare_render(bool interactive);

 private:
  void note_interaction();
  bool ensure_gl();
  void render_image();
  void release_gl();
  void on_vtk_event(vtkObject* caller, unsigned long event_id, void* call_data);
  void sync_render_window_size() const;

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  CameraMode mode_ = CameraMode::kTopDown2D;
  Qt::MouseButton drag_button_ = Qt::NoButton;
  QPointF press_pos_;
  QPointF last_pos_;
  bool dragged_ = false;
  std::unique_ptr<QOpenGLContext> context_;
  std::unique_ptr<QOffscreenSurface> surface_;
  QImage image_;              // the last render (device pixels)
  bool image_stale_ = true;   // the scene or the size changed since image_ was rendered
  bool interacting_ = false;  // a camera change less than the settle time ago
  QTimer settle_timer_;       // the full-detail render after the camera stops
};

}  // namespace parkmap
