#include "rotavg/widgets/vtk_view.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QWheelEvent>
#include <cmath>

namespace rotavg::widgets {

namespace {
// A press and release closer than this (logical pixels) is a click, not a drag.
constexpr double click_slop = 3.0;

QSize device_size(const QWidget* w) {
  // Same rounding as QOpenGLWidget uses for its framebuffer.
  return w->size() * w->devicePixelRatioF();
}
}  // namespace

QSurfaceFormat VtkView::default_format() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setRedBufferSize(8);
  f.setGreenBufferSize(8);
  f.setBlueBufferSize(8);
  f.setAlphaBufferSize(8);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setSamples(0);  // same raster as the headless snapshots
  f.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  return f;
}

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);

  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetOwnContext(false);        // Qt owns the context
  window_->SetFrameBlitModeToNoBlit();  // paintGL blits into Qt's framebuffer
  window_->SetForceMaximumHardwareLineWidth(1);
  window_->SetMultiSamples(0);
  window_->SetReadyForRendering(false);  // until initializeGL
  for (auto id : {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
                  vtkCommand::WindowFrameEvent}) {
    window_->AddObserver(id, this, &VtkView::on_window_event);
  }

  interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  interactor_->SetRenderWindow(window_);
  // Renders only happen in paintGL: the interactor's requests become update().
  interactor_->EnableRenderOff();
  interactor_->AddObserver(vtkCommand::RenderEvent, this, &VtkView::on_render_request);
  // VTK's style says when a drag moves the camera (rotate, pan, dolly, spin).
  for (unsigned long id : {vtkCommand::StartInteractionEvent, vtkCommand::EndInteractionEvent})
    interactor_->AddObserver(id, this, &VtkView::on_interaction);
  wheel_rest_ = new QTimer(this);
  wheel_rest_->setSingleShot(true);
  wheel_rest_->setInterval(250);
  connect(wheel_rest_, &QTimer::timeout, this, [this] {
    emit moving_changed(false);
    request_render();
  });
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor_->SetInteractorStyle(style);
  interactor_->Initialize();  // enables it; its render request waits for paintGL
}

VtkView::~VtkView() {
  // ~QOpenGLWidget destroys the context after this object is gone.
  disconnect(context_connection_);
  if (gl_ready_) {
    makeCurrent();
    window_->Finalize();
    doneCurrent();
  }
  window_->RemoveAllObservers();
  interactor_->RemoveAllObservers();
}

vtkGenericOpenGLRenderWindow* VtkView::render_window() const { return window_; }

void VtkView::request_render() {
  dirty_ = true;
  update();
}

void VtkView::on_window_event(vtkObject*, unsigned long id, void* data) {
  switch (id) {
    case vtkCommand::WindowMakeCurrentEvent:
      // Not QOpenGLWidget::makeCurrent(): that also binds Qt's framebuffer,
      // and VTK calls MakeCurrent between binding its own framebuffer and
      // attaching textures to it, which would then land on Qt's.
      if (context() && QOpenGLContext::currentContext() != context()) {
        context()->makeCurrent(context()->surface());
      }
      break;
    case vtkCommand::WindowIsCurrentEvent:
      *static_cast<bool*>(data) = context() && QOpenGLContext::currentContext() == context();
      break;
    case vtkCommand::WindowFrameEvent:
      // A render outside paintGL (e.g. hardware picking) left a new image.
      if (!in_paint_) update();
      break;
    default:
      break;
  }
}

void VtkView::on_render_request(vtkObject*, unsigned long, void*) { request_render(); }

void VtkView::initializeGL() {
  // A new context (first show, or the widget moved to another top level).
  disconnect(context_connection_);
  context_connection_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    if (!gl_ready_) return;
    makeCurrent();
    window_->Finalize();
    window_->SetReadyForRendering(false);
    gl_ready_ = false;
    doneCurrent();
  });
  window_->SetReadyForRendering(true);
  window_->OpenGLInitContext();
  gl_ready_ = true;
  update_size();
  dirty_ = true;
}

void VtkView::update_size() {
  const double dpr = devicePixelRatioF();
  const QSize dev = device_size(this);
  interactor_->UpdateSize(dev.width(), dev.height());
  window_->SetSize(dev.width(), dev.height());
  // Text and line sizes follow the device pixel ratio, as on any high-DPI screen.
  window_->SetDPI(text_follows_ratio_ ? static_cast<int>(std::lround(72.0 * dpr)) : 72);
  dirty_ = true;
}

void VtkView::resizeGL(int, int) { update_size(); }

bool VtkView::begin_gl() {
  if (!gl_ready_) return false;
  makeCurrent();
  // Qt changed GL state behind VTK's back: resynchronise VTK's tracker, keep
  // Qt's state to restore, and use the depth test VTK expects.
  vtkOpenGLState* st = window_->GetState();
  st->Reset();
  st->Push();
  st->vtkglDepthFunc(GL_LEQUAL);
  return true;
}

void VtkView::end_gl() { window_->GetState()->Pop(); }

void VtkView::paintGL() {
  if (!gl_ready_) return;
  const QSize dev = device_size(this);
  if (window_->GetSize()[0] != dev.width() || window_->GetSize()[1] != dev.height()) {
    update_size();
  }
  begin_gl();
  const bool render = dirty_;
  if (render) {
    in_paint_ = true;
    window_->Render();
    in_paint_ = false;
    dirty_ = false;
  }
  blit_to_widget();
  end_gl();
  if (render) emit frame_rendered();
}

void VtkView::blit_to_widget() {
  vtkOpenGLFramebufferObject* display = window_->GetDisplayFramebuffer();
  if (!display) return;
  vtkOpenGLState* st = window_->GetState();
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  const QSize dev = device_size(this);
  st->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum buffers[1] = {GL_COLOR_ATTACHMENT0};
  f->glDrawBuffers(1, buffers);
  st->vtkglDisable(GL_SCISSOR_TEST);
  int* src = window_->GetRenderFramebuffer()->GetLastSize();
  window_->BlitDisplayFramebuffer(0, 0, 0, src[0], src[1], 0, 0, dev.width(), dev.height(),
                                  GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // Opaque alpha: otherwise Qt composes the view with what is behind it.
  st->vtkglViewport(0, 0, dev.width(), dev.height());
  st->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  st->vtkglClearColor(0.f, 0.f, 0.f, 1.f);
  f->glClear(GL_COLOR_BUFFER_BIT);
  st->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

QPoint VtkView::to_display(QPointF logical) const {
  const double dpr = devicePixelRatioF();
  const QSize dev = device_size(this);
  const int x = static_cast<int>(std::lround(logical.x() * dpr));
  const int y = static_cast<int>(std::lround(logical.y() * dpr));
  return {x, dev.height() - y - 1};
}

void VtkView::set_event_position(QPointF logical, Qt::KeyboardModifiers mods, int repeat) {
  const QPoint p = to_display(logical);
  interactor_->SetEventInformation(p.x(), p.y(), (mods & Qt::ControlModifier) ? 1 : 0,
                                   (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor_->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

void VtkView::mousePressEvent(QMouseEvent* e) {
  set_event_position(e->position(), e->modifiers(),
                     e->type() == QEvent::MouseButtonDblClick ? 1 : 0);
  switch (e->button()) {
    case Qt::LeftButton:
      press_pos_ = e->position();
      press_moved_ = false;
      interactor_->InvokeEvent(vtkCommand::LeftButtonPressEvent, e);
      break;
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonPressEvent, e);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonPressEvent, e);
      break;
    default:
      break;
  }
}

void VtkView::mouseReleaseEvent(QMouseEvent* e) {
  set_event_position(e->position(), e->modifiers());
  switch (e->button()) {
    case Qt::LeftButton: {
      interactor_->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, e);
      const QPointF d = e->position() - press_pos_;
      if (!press_moved_ && std::hypot(d.x(), d.y()) <= click_slop) {
        emit clicked(to_display(e->position()));
      }
      break;
    }
    case Qt::MiddleButton:
      interactor_->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent, e);
      break;
    case Qt::RightButton:
      interactor_->InvokeEvent(vtkCommand::RightButtonReleaseEvent, e);
      break;
    default:
      break;
  }
}

void VtkView::mouseMoveEvent(QMouseEvent* e) {
  const QPointF d = e->position() - press_pos_;
  if (std::hypot(d.x(), d.y()) > click_slop) press_moved_ = true;
  set_event_position(e->position(), e->modifiers());
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent, e);
}

void VtkView::on_interaction(vtkObject*, unsigned long id, void*) {
  // A drag's start and end; the wheel's zoom starts and ends at once, and
  // wheel_rest_ ends a run of those instead.
  if (id == vtkCommand::StartInteractionEvent) {
    if (wheel_rest_->isActive() || dragging_) return;
    dragging_ = true;
    emit moving_changed(true);
  } else if (dragging_ && !wheel_rest_->isActive()) {
    dragging_ = false;
    emit moving_changed(false);
    request_render();
  }
}

namespace {
// The world point under display pixel `p` at the depth of the camera's focal
// point, or false when nothing there can be projected.
bool world_under(vtkRenderer* r, const QPoint& p, double out[3]) {
  double focal[4];
  r->GetActiveCamera()->GetFocalPoint(focal);
  focal[3] = 1.0;
  r->SetWorldPoint(focal);
  r->WorldToDisplay();
  const double depth = r->GetDisplayPoint()[2];
  r->SetDisplayPoint(p.x(), p.y(), depth);
  r->DisplayToWorld();
  const double* w = r->GetWorldPoint();
  if (!(std::abs(w[3]) > 1e-300)) return false;
  for (int i = 0; i < 3; ++i) out[i] = w[i] / w[3];
  return std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]);
}
}  // namespace

void VtkView::wheelEvent(QWheelEvent* e) {
  set_event_position(e->position(), e->modifiers());
  const int dy = e->angleDelta().y();
  if (dy != 0 && !wheel_rest_->isActive()) emit moving_changed(true);
  if (dy != 0) wheel_rest_->start();
  // Zoom towards the cursor: the point under it stays under it.
  const QPoint at = to_display(e->position());
  vtkRenderer* r = dy != 0 ? interactor_->FindPokedRenderer(at.x(), at.y()) : nullptr;
  double before[3] = {0, 0, 0};
  const bool anchored = r && r->GetActiveCamera() && world_under(r, at, before);
  if (dy > 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, e);
  } else if (dy < 0) {
    interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, e);
  }
  double after[3];
  if (anchored && world_under(r, at, after)) {
    vtkCamera* cam = r->GetActiveCamera();
    double pos[3], focal[3];
    cam->GetPosition(pos);
    cam->GetFocalPoint(focal);
    for (int i = 0; i < 3; ++i) {
      pos[i] += before[i] - after[i];
      focal[i] += before[i] - after[i];
    }
    cam->SetPosition(pos);
    cam->SetFocalPoint(focal);
    r->ResetCameraClippingRange();
    update();
  }
  e->accept();
}

void VtkView::keyPressEvent(QKeyEvent* e) {
  // VTK's default key bindings (q/e quit, 3 stereo, w wireframe, ...) make no
  // sense in this application: the view handles its own keys and reports the
  // rest instead of forwarding characters to the interactor style.
  emit key_pressed(e->key());
  e->accept();
}

void VtkView::keyReleaseEvent(QKeyEvent* e) { e->accept(); }

}  // namespace rotavg::widgets
