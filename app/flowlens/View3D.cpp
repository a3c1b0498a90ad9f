#include "View3D.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <tuple>

#include "PlaneFlowView.h"
#include "flowlens/analysis/SurfaceColour.h"
#include "flowlens/analysis/SurfaceFlow.h"
#include "flowlens/pipeline/CaseFiles.h"
#include "flowlens/render/CutawaySearch.h"
#include "flowlens/render/Palette.h"
#include "flowlens/render/Shapes.h"
#include "flowlens/review/CaseScene.h"
#include "flowlens/review/CrossSection.h"

namespace flowlens::workstation {

namespace {
const glm::vec3 kBackground(0.08f, 0.09f, 0.11f);
}  // namespace

View3D::View3D(QWidget* parent) : QOpenGLWidget(parent) {
  setObjectName("3d");
  setMinimumSize(200, 160);
}

void View3D::requestOpenGlFormat() {
  QSurfaceFormat format;
  format.setVersion(4, 5);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
}

View3D::~View3D() {
  // QOpenGLWidget's destructor destroys the context after ours has run: no call back into us.
  if (QOpenGLContext* qt = context()) disconnect(qt, nullptr, this, nullptr);
  releaseGl();
}

void View3D::releaseGl() {
  background_.reset();  // its running job finishes first; what it posts back is dropped with us
  requested_.reset();
  still_ = {};
  if (!renderer_) return;
  makeCurrent();
  renderer_.reset();  // while the context it was made on is current and its wrapper alive
  context_.reset();
  doneCurrent();
}

void View3D::setResults(std::shared_ptr<const pipeline::CorrectionResult> correction,
                        std::shared_ptr<const pipeline::SegmentationResult> segmentation,
                        std::shared_ptr<const pipeline::AnalysisResult> analysis) {
  const bool first = !segmentation_ && segmentation;
  correction_ = std::move(correction);
  segmentation_ = std::move(segmentation);
  analysis_ = std::move(analysis);
  rebuildScene(first);
}

void View3D::setCamera(const render::Camera& camera) {
  camera_ = camera;
  cameraGiven_ = true;
  cameraChanged();
}

void View3D::cameraChanged() {
  ++viewVersion_;
  update();
  emit viewChanged();
}

void View3D::setCutaways(std::vector<render::Cutaway> cutaways, float cutLineWidthMm,
                         std::size_t editableFrom) {
  cutaways_ = std::move(cutaways);
  cutLineWidthMm_ = cutLineWidthMm;
  editableFrom_ = editableFrom;
  // A follow step or a search may land mid-drag: the drag goes on while its cutaway is there.
  if (handleDrag_ && (handleDrag_->index < editableFrom_ || handleDrag_->index >= cutaways_.size()))
    handleDrag_.reset();
  applyCutaways();
}

render::CutawayHandles View3D::handlesOf(std::size_t index) const {
  return render::handlesOf(cutaways_.at(index), camera_, static_cast<float>(width()),
                           static_cast<float>(height()));
}

bool View3D::inFrontOfEye(const render::Cutaway& cutaway) const {
  return glm::dot(cutaway.centreLps - camera_.eyeLps(), -camera_.eyeDirection) > 0.0f;
}

void View3D::applyCutaways() {
  auto scene = std::make_shared<render::Scene>(*scene_);
  scene->cutaways = cutaways_;
  scene->cutLineWidthMm = cutLineWidthMm_;
  scene_ = std::move(scene);
  ++contentVersion_;
  update();
}

void View3D::setFrame(int frame) {
  frame_ = frame;
  rebuildScene(false);
}

void View3D::setHighlight(TriangleMesh surface) {
  if (surface.pointsLps.empty() && highlight_.pointsLps.empty()) return;
  highlight_ = std::move(surface);
  rebuildScene(false);
}

void View3D::setPathlines(PolylineSet lines, std::vector<float> speedsCmS,
                          const std::vector<float>* scaleSpeedsCmS) {
  if (lines.lines.empty() && pathlines_.lines.empty()) return;
  pathlines_ = std::move(lines);
  pathlineSpeeds_ = std::move(speedsCmS);
  pathlineScaleSpeeds_ = scaleSpeedsCmS ? *scaleSpeedsCmS : std::vector<float>{};
  if (pathlines_.lines.empty()) pathlineLegend_.reset();
  rebuildScene(false);
}

void View3D::setWallShear(std::shared_ptr<const analysis::WallShear> shear) {
  wallShear_ = std::move(shear);
  if (analysis::isWallShearColouring(colouring_)) rebuildScene(false);
}

void View3D::setCursorLps(const Eigen::Vector3d& lps) {
  cursor_ = lps;
  rebuildScene(false);
}

void View3D::setSelectedTrack(int track) {
  if (track == selectedTrack_) return;
  selectedTrack_ = track;
  rebuildScene(false);
}

int View3D::highlightedMeshes() const {
  return static_cast<int>(std::count_if(
      scene_->meshes.begin(), scene_->meshes.end(),
      [](const render::SceneMesh& m) { return m.colour == render::kSelectionColour; }));
}

void View3D::rebuildScene(bool refit) {
  std::vector<pipeline::TrackSurface> tracks;
  const auto* primary = analysis_ ? analysis_->vortices.primary() : nullptr;
  const auto f = static_cast<std::size_t>(frame_);
  if (primary && f < primary->surfaces.size()) {
    const auto& surface = primary->surfaces[f];
    tracks = pipeline::surfacesByTrack(surface.mesh, &surface.trackPerPoint);
  }
  render::Scene scene =
      review::caseScene(segmentation_ ? &segmentation_->surface : nullptr, std::move(tracks),
                        analysis::criterionName(analysis::kPrimaryCriterion), selectedTrack_);
  if (!highlight_.pointsLps.empty())
    scene.meshes.push_back(
        {"selection", highlight_, render::kSelectionColour, render::MeshRole::Selection});
  if (!pathlines_.lines.empty())
    pathlineLegend_ =
        review::addPathlines(scene, pathlines_, pathlineSpeeds_, review::kPathlineTubeRadiusMm,
                             pathlineScaleSpeeds_.empty() ? nullptr : &pathlineScaleSpeeds_);
  const auto selected = review::meshesOfRole(scene, render::MeshRole::Selection);
  render::markInterestByRole(
      scene, selected.empty() ? review::meshesOfRole(scene, render::MeshRole::Vortex) : selected);
  if (cursor_ && !scene.meshes.empty()) {
    // About 1.5 % of the scene's size, so that it shows whatever the zoom of a whole case.
    const auto [low, high] = scene.bounds();
    const float radius = std::max(1.0f, 0.015f * glm::length(high - low));
    scene.meshes.push_back({"cursor", render::sphere(cursor_->cast<float>(), radius, 16, 8),
                            render::kCursorColour, render::MeshRole::Marker});
    scene.meshes.back().cuttable = false;
    scene.meshes.back().interest.assign(scene.meshes.back().mesh.pointsLps.size(), 0.0f);
  }
  scene.cutaways = cutaways_;
  scene.cutLineWidthMm = cutLineWidthMm_;
  if (style_ == render::DisplayStyle::Lic) addSurfaceVelocity(scene);
  if (refit && !cameraGiven_ && !scene.meshes.empty()) {
    const auto [low, high] = scene.bounds();
    // From the left: an aorta shows its arch, which from the front hides behind itself.
    camera_ = render::Camera::fit(render::ViewPreset::Left, low, high);
    ++viewVersion_;
  }
  scene_ = std::make_shared<const render::Scene>(std::move(scene));
  ++contentVersion_;
  update();
  emit viewChanged();
}

void View3D::addSurfaceVelocity(render::Scene& scene) {
  if (!correction_ || !correction_->series) return;
  const FlowSeries& series = *correction_->series;
  if (static_cast<std::size_t>(frame_) >= series.frameCount()) return;
  // Distance from the cursor, or from the middle of the scene before there is one.
  const auto [low, high] = scene.bounds();
  const glm::vec3 middle = 0.5f * (low + high);
  const Eigen::Vector3f from =
      cursor_ ? cursor_->cast<float>() : Eigen::Vector3f(middle.x, middle.y, middle.z);
  // The vessel's velocity inside the lumen, as `render --style lic` samples it.
  colourRange_ = *review::addSurfaceVelocity(scene, series, static_cast<std::size_t>(frame_),
                                             analysis::defaultWallInsetMm(series), colouring_, from,
                                             wallShear_.get());
}

void View3D::requestStillFrame(int width, int height) {
  const StillKey key{viewVersion_, contentVersion_, width, height};
  if (requested_ == key) return;
  requested_ = key;
  submitStillJob(key);
}

void View3D::submitStillJob(const StillKey& key) {
  render::StyleParameters p;
  const render::DisplayStyle style = style_;
  if (style == render::DisplayStyle::Lic) {
    p.lic.colouring = render::LicColouring::Scalar;
    std::tie(p.lic.scalarLow, p.lic.scalarHigh) = colourRange_;
    const auto frames = correction_ && correction_->series ? correction_->series->frameCount() : 1;
    p.lic.noisePhase = static_cast<float>(frame_ % std::max<std::size_t>(frames, 1)) /
                       static_cast<float>(std::max<std::size_t>(frames, 1));
    p.lic.iterations = kLicStepIterations;
  }
  const std::uint64_t job = ++jobsSubmitted_;
  background_->submit([this, key, job, style, p, scene = scene_,
                       camera = camera_](render::Renderer& renderer) {
    StillFrame frame{key, job, {}, 0};
    try {
      if (style == render::DisplayStyle::Lic) {
        const auto r = renderer.renderLic(*scene, camera, key.width, key.height, p.lic, kBackground,
                                          false, true);
        frame.licIterations = r.iterationsDone;
        frame.image =
            QImage(r.image.pixels.data(), key.width, key.height, QImage::Format_RGBA8888).copy();
      } else {
        const auto r = render::renderInStyle(renderer, *scene, camera, key.width, key.height, style,
                                             p, kBackground);
        frame.image = QImage(r.pixels.data(), r.width, r.height, QImage::Format_RGBA8888).copy();
      }
    } catch (const std::exception&) {
      // Too many layers for the buffer (RenderError), or no memory for it: the stand-in stays.
    }
    // Queued to the GUI thread; dropped if the view is gone by then.
    QMetaObject::invokeMethod(
        this, [this, frame = std::move(frame)]() mutable { takeStillFrame(std::move(frame)); },
        Qt::QueuedConnection);
  });
}

void View3D::takeStillFrame(StillFrame frame) {
  lastJobArrived_ = frame.job;
  if (frame.key.view != viewVersion_) return;  // the camera or the style moved on
  still_ = std::move(frame);
  if (style_ == render::DisplayStyle::Lic) licIterations_ = still_.licIterations;
  update();
  emit stillFrameArrived();
}

bool View3D::wantsStillFrame() const {
  const bool animating = playing_ && style_ == render::DisplayStyle::Lic;
  const bool still = !dragging_ && !busy_ && (!playing_ || animating);
  return still && !render::isOpaque(style_) && !scene_->meshes.empty() && background_;
}

bool View3D::stillFramePending() const {
  return wantsStillFrame() && requested_ && !(still_.key == *requested_);
}

QImage View3D::grabCurrentFrame(int timeoutMs) {
  QImage image = grabFramebuffer();
  QElapsedTimer clock;
  clock.start();
  while (stillFramePending() && clock.elapsed() < timeoutMs) {
    QEventLoop wait;
    connect(this, &View3D::stillFrameArrived, &wait, &QEventLoop::quit);
    QTimer::singleShot(100, &wait, &QEventLoop::quit);
    wait.exec();
    if (!stillFramePending()) image = grabFramebuffer();
  }
  return image;
}

void View3D::initializeGL() {
  QOpenGLContext* qt = context();
  // Qt makes a new context when the widget moves to another window (the dock floated or
  // docked again), and calls this again: the old renderer must go with the old context.
  connect(qt, &QOpenGLContext::aboutToBeDestroyed, this, &View3D::releaseGl, Qt::UniqueConnection);
  try {
    context_ = render::wrapHostContext(
        [this] { makeCurrent(); },
        [qt](const char* name) { return reinterpret_cast<void*>(qt->getProcAddress(name)); });
    renderer_ = std::make_unique<render::Renderer>(*context_);
    description_ = QString::fromStdString(renderer_->glDescription());
    background_ = std::make_unique<render::BackgroundRenderer>([this](const std::string& why) {
      QMetaObject::invokeMethod(
          this,
          [this, why = QString::fromStdString(why)] {
            background_.reset();
            requested_.reset();
            description_ += "; the transparent styles are unavailable: " + why;
            setToolTip(description_);
            update();
          },
          Qt::QueuedConnection);
    });
  } catch (const std::exception& e) {
    // No OpenGL 4.5 core here: the view says so, the rest of the window works.
    renderer_.reset();
    error_ = QString("The 3D view needs OpenGL 4.5 core: ") + e.what();
  }
}

void View3D::paintGL() {
  if (!renderer_) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(20, 23, 28));
    painter.setPen(Qt::white);
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, error_);
    return;
  }
  const qreal ratio = devicePixelRatioF();
  const int w = static_cast<int>(width() * ratio), h = static_cast<int>(height() * ratio);
  const bool still = !dragging_ && !busy_;
  QImage image;
  if (wantsStillFrame()) {
    requestStillFrame(w, h);
    const StillKey& shown = still_.key;
    if (shown.view == viewVersion_ && shown.width == w && shown.height == h) image = still_.image;
    // A still flow texture refines itself, a step of iterations after another.
    const bool refining = style_ == render::DisplayStyle::Lic && !playing_ && !image.isNull() &&
                          shown.content == contentVersion_ && licIterations_ < kLicStillIterations;
    if (refining && lastJobArrived_ == jobsSubmitted_) submitStillJob(shown);
  }
  if (image.isNull()) {
    // The scene's meshes drawn straight into the widget's framebuffer (no read-back).
    const bool gooch = still && style_ == render::DisplayStyle::Gooch;
    renderer_->drawOpaqueInto(defaultFramebufferObject(), *scene_, camera_, w, h,
                              gooch ? render::OpaqueStyle::Gooch : render::OpaqueStyle::Phong,
                              kBackground);
    drawn_ = gooch ? render::DisplayStyle::Gooch : render::DisplayStyle::Phong;
  } else {
    image.setDevicePixelRatio(ratio);
    QPainter painter(this);
    painter.drawImage(QPointF(0, 0), image);
    drawn_ = style_;
  }
  drawTriad();
  drawPlanes();
  drawHandles();
}

// A disc at each editable cutaway's centre (move) and a square on its rim (scale).
void View3D::drawHandles() {
  if (editableFrom_ >= cutaways_.size()) return;
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  for (std::size_t i = editableFrom_; i < cutaways_.size(); ++i) {
    if (!inFrontOfEye(cutaways_[i])) continue;
    const auto h = handlesOf(i);
    const QPointF move(h.move.x, h.move.y), rim(h.resize.x, h.resize.y);
    painter.setPen(QPen(QColor(255, 184, 0), 1.5));  // the cut lines' amber
    painter.drawLine(move, rim);
    painter.setBrush(QColor(255, 255, 255));
    painter.drawEllipse(move, 6.0, 6.0);
    painter.drawRect(QRectF(rim - QPointF(5, 5), QSizeF(10, 10)));
  }
}

void View3D::setPlaying(bool playing) {
  playing_ = playing;
  update();
}

void View3D::setBusy(bool busy) {
  busy_ = busy;
  update();
}

void View3D::setFlowColouring(analysis::SurfaceColouring colouring) {
  if (colouring == colouring_) return;
  colouring_ = colouring;
  ++viewVersion_;  // another picture: the last one is no stand-in for it
  rebuildScene(false);
}

QString View3D::colourLegend() const {
  QString legend;
  if (style_ == render::DisplayStyle::Lic && correction_)
    legend = QString::fromStdString(analysis::colourLegend(colouring_, colourRange_));
  if (pathlineLegend_)
    legend += QString("%1pathlines: speed %2 (blue) to %3 %4 (red)")
                  .arg(legend.isEmpty() ? "" : " · ")
                  .arg(double(pathlineLegend_->low), 0, 'f', 0)
                  .arg(double(pathlineLegend_->high), 0, 'f', 0)
                  .arg(QString::fromStdString(pathlineLegend_->unit));
  return legend;
}

void View3D::setStyle(render::DisplayStyle style) {
  style_ = style;
  ++viewVersion_;
  rebuildScene(false);  // the flow texture needs the surfaces' velocity
}

void View3D::setPlanes(const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                       int selected) {
  planes_ = planes;
  selectedPlane_ = selected;
  update();
}

std::vector<QPolygonF> View3D::planeOutlines() const {
  std::vector<QPolygonF> outlines;
  const auto w = static_cast<float>(width()), h = static_cast<float>(height());
  for (const auto& plane : planes_) {
    QPolygonF outline;
    for (const auto& p : review::planeOutlineLps(plane)) {
      const glm::vec2 at = camera_.imagePointOf(glm::vec3(p.x(), p.y(), p.z()), w, h);
      outline << QPointF(at.x, at.y);
    }
    outlines.push_back(outline);
  }
  return outlines;
}

// The planes over the picture (not hidden by the surfaces: a reader looks for them).
void View3D::drawPlanes() {
  if (planes_.empty()) return;
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const auto outlines = planeOutlines();
  for (std::size_t i = 0; i < outlines.size(); ++i) {
    const bool selected = static_cast<int>(i) == selectedPlane_;
    painter.setPen(QPen(QColor(0, 0, 0, 160), selected ? 4.5 : 3.0));
    painter.drawPolygon(outlines[i]);
    painter.setPen(QPen(planeColour(static_cast<int>(i)), selected ? 2.5 : 1.5));
    painter.drawPolygon(outlines[i]);
    if (selected && !outlines[i].isEmpty())
      painter.drawText(outlines[i].boundingRect().topRight() + QPointF(4, 0),
                       QString::fromStdString(planes_[i].name));
  }
}

// The patient axes as the camera sees them, in the lower left corner.
void View3D::drawTriad() {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const glm::mat4 view = camera_.view();
  const QPointF centre(40, height() - 40);
  const struct {
    glm::vec3 axis;
    const char* positive;
    const char* negative;
    QColor colour;
  } axes[] = {{{1, 0, 0}, "L", "R", QColor(230, 90, 90)},
              {{0, 1, 0}, "P", "A", QColor(90, 200, 90)},
              {{0, 0, 1}, "S", "I", QColor(100, 140, 255)}};
  for (const auto& a : axes) {
    const glm::vec4 d = view * glm::vec4(a.axis, 0.0f);
    const QPointF tip = centre + QPointF(d.x, -d.y) * 26.0;
    painter.setPen(QPen(a.colour, 2));
    painter.drawLine(centre, tip);
    painter.drawText(centre + QPointF(d.x, -d.y) * 34.0 - QPointF(4, -4), a.positive);
  }
  painter.setPen(Qt::white);
  painter.drawText(QRect(8, height() - 26, width() - 16, 20), Qt::AlignRight, colourLegend());
  painter.drawText(QRect(8, 6, width() - 16, 20), Qt::AlignLeft,
                   segmentation_ ? QString("frame %1").arg(frame_) : QString("no vessel yet"));
}

void View3D::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = pressedAt_ = event->position();
  dragging_ = true;
  const glm::vec2 at(event->position().x(), event->position().y());
  constexpr float kGrabPixels = 8.0f;
  for (std::size_t i = editableFrom_; i < cutaways_.size(); ++i) {
    if (!inFrontOfEye(cutaways_[i])) continue;
    const auto h = handlesOf(i);
    const bool onRim = glm::length(at - h.resize) < kGrabPixels;
    if (onRim || glm::length(at - h.move) < kGrabPixels) {
      handleDrag_ = HandleDrag{i, cutaways_[i], onRim};
      return;
    }
  }
}

void View3D::mouseReleaseEvent(QMouseEvent* event) {
  dragging_ = false;
  update();  // back to the full style
  if (handleDrag_) {
    const HandleDrag drag = *handleDrag_;
    handleDrag_.reset();
    if (drag.index < cutaways_.size() &&
        (cutaways_[drag.index].centreLps != drag.start.centreLps ||
         cutaways_[drag.index].halfSizeMm != drag.start.halfSizeMm))
      emit cutawayEdited(drag.index, cutaways_[drag.index], drag.resize);
    return;
  }
  const QPointF p = event->position();
  if ((p - pressedAt_).manhattanLength() > 3.0) return;  // the camera moved: no pick
  const glm::vec3 eye = camera_.eyeLps();
  const glm::vec3 ray =
      camera_.rayThrough(static_cast<float>(p.x()), static_cast<float>(p.y()),
                         static_cast<float>(width()), static_cast<float>(height()));
  emit rayPicked(Eigen::Vector3d(eye.x, eye.y, eye.z), Eigen::Vector3d(ray.x, ray.y, ray.z));
}

void View3D::mouseMoveEvent(QMouseEvent* event) {
  if (handleDrag_) {
    lastMouse_ = event->position();
    const float w = static_cast<float>(width()), h = static_cast<float>(height());
    const glm::vec2 from(pressedAt_.x(), pressedAt_.y()),
        to(event->position().x(), event->position().y());
    const auto& d = *handleDrag_;
    cutaways_[d.index] = d.resize ? render::resizedInImage(d.start, camera_, w, h, to)
                                  : render::movedInImage(d.start, camera_, h, from, to);
    applyCutaways();
    return;
  }
  const QPointF d = event->position() - lastMouse_;
  lastMouse_ = event->position();
  // Ctrl and a drag (or the middle button) pan, as in the slices; a plain drag orbits.
  if (event->modifiers().testFlag(Qt::ControlModifier) || event->buttons() & Qt::MiddleButton)
    camera_.pan(static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(height()));
  else
    camera_.orbit(static_cast<float>(-d.x() * 0.5), static_cast<float>(d.y() * 0.5));
  cameraChanged();
}

void View3D::wheelEvent(QWheelEvent* event) {
  camera_.zoom(event->angleDelta().y() > 0 ? 1.1f : 1.0f / 1.1f);
  cameraChanged();
}

}  // namespace flowlens::workstation
