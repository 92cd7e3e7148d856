// A QOpenGLWidget that hosts a vtkGenericOpenGLRenderWindow (Qt6; Debian's
// VTK Qt module is Qt5 and is not used). VTK renders into its own
// framebuffers inside Qt's context; paintGL blits VTK's display framebuffer
// into the widget's framebuffer. Mouse, wheel and key events drive a
// vtkGenericRenderWindowInteractor with a trackball camera, in device pixels.
#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <QOpenGLWidget>
#include <QPoint>
#include <QSurfaceFormat>
#include <QTimer>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;
class vtkRenderer;

namespace rotavg::widgets {

class VtkView : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  // The format VTK needs: OpenGL 3.2 core, depth and stencil, no
  // multisampling. Set it as the default before QApplication exists.
  static QSurfaceFormat default_format();

  vtkGenericOpenGLRenderWindow* render_window() const;

  // Marks the VTK image stale; the next paint renders it.
  void request_render();

  // Runs `f` with the context current and VTK's GL state tracking reset, for
  // work that may draw (hardware picking). Returns false before initializeGL.
  template <class F>
  bool with_context(F&& f) {
    if (!begin_gl()) return false;
    f();
    end_gl();
    return true;
  }

  // Widget (logical) position to VTK display coordinates (device pixels,
  // origin bottom-left).
  QPoint to_display(QPointF logical) const;

 signals:
  // A left click without drag, in VTK display coordinates.
  void clicked(QPoint display);
  // Emitted after a paint that rendered VTK's image.
  void frame_rendered();
  // Keys the view does not consume itself (e.g. 'r' reset).
  void key_pressed(int key);
  // The camera starts or stops moving under the mouse (a drag, or wheel
  // turns until 250 ms pass without one): a scene may draw less meanwhile.
  void moving_changed(bool moving);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;

  // Off: VTK's DPI stays 72 whatever the device pixel ratio, for a view
  // that sizes its text in device pixels itself (the plot panel).
  void set_text_follows_ratio(bool on) { text_follows_ratio_ = on; }

 private:
  void on_window_event(vtkObject* caller, unsigned long id, void* data);
  void on_render_request(vtkObject* caller, unsigned long id, void* data);
  void on_interaction(vtkObject* caller, unsigned long id, void* data);
  void set_event_position(QPointF logical, Qt::KeyboardModifiers mods, int repeat = 0);
  void update_size();
  void blit_to_widget();
  bool begin_gl();
  void end_gl();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  bool gl_ready_ = false;
  bool dirty_ = true;
  bool in_paint_ = false;
  bool text_follows_ratio_ = true;
  QMetaObject::Connection context_connection_;
  QPointF press_pos_;
  bool press_moved_ = false;
  bool dragging_ = false;
  QTimer* wheel_rest_ = nullptr;  // ends a run of wheel turns
};

}  // namespace rotavg::widgets
