#pragma once
// The 3D view: the vessel surface and the current frame's vortex surfaces (the primary
// criterion's, one colour per track), drawn by modules/render on the widget's own context, with
// an orientation triad (L, P, S), and the selection (a picked vortex or brushed voxels) in
// magenta. Drag to orbit, wheel to zoom, click to pick a vortex. Opaque shading goes straight
// into the widget's framebuffer; smart transparency (the default at rest) needs its
// illustration buffer read back, so while the camera moves the view draws opaque and returns
// to transparency when the mouse is released.

#include <QOpenGLWidget>
#include <memory>
#include <optional>

#include "flowlens/pipeline/StageResults.h"
#include "flowlens/render/Camera.h"
#include "flowlens/render/DisplayStyle.h"
#include "flowlens/render/GlContext.h"
#include "flowlens/render/Renderer.h"
#include "flowlens/render/Scene.h"

namespace flowlens::workstation {

class View3D : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit View3D(QWidget* parent = nullptr);
  ~View3D() override;
  // The context the renderer needs (OpenGL 4.5 core, depth): call before the QApplication.
  static void requestOpenGlFormat();

  // The corrected velocity drives the flow texture (style lic).
  void setResults(std::shared_ptr<const pipeline::CorrectionResult> correction,
                  std::shared_ptr<const pipeline::SegmentationResult> segmentation,
                  std::shared_ptr<const pipeline::AnalysisResult> analysis);
  void setFrame(int frame);
  // Brushed voxels' surface in the current frame (empty: none), and the picked vortex track
  // (0: none), both drawn in the selection colour.
  void setHighlight(TriangleMesh surface);
  void setSelectedTrack(int track);
  // The shared cursor (LPS mm), drawn as a small green ball (the slices' cursor colour).
  void setCursorLps(const Eigen::Vector3d& lps);
  const std::optional<Eigen::Vector3d>& cursorLps() const { return cursor_; }
  // Meshes drawn in the selection colour.
  int highlightedMeshes() const;
  const render::Camera& camera() const { return camera_; }
  // A camera given (a restored session) is kept when the first vessel arrives.
  void setCamera(const render::Camera& camera);
  int frame() const { return frame_; }
  // Any of the renderer's styles (render/DisplayStyle.h), to compare them on the case.
  void setStyle(render::DisplayStyle style);
  // While time plays (cine), the view draws opaque too (smart transparency takes about half a
  // second a frame on a 2-core CPU), except the flow texture, which then animates: a few
  // diffusion steps per frame carried over from the last.
  void setPlaying(bool playing);
  // While a run is on, too: on a 2-core CPU a still smart frame competing with the run blocked
  // the GUI thread for 19 s and tripled the run (bench/gui_responsiveness).
  void setBusy(bool busy);
  render::DisplayStyle style() const { return style_; }
  // The style the last frame was drawn in (Phong while the camera moves, or when the chosen
  // style failed).
  render::DisplayStyle drawnStyle() const { return drawn_; }
  std::size_t meshCount() const { return scene_.meshes.size(); }
  // The diffusion steps of the flow texture on screen (style lic), and where a still view's
  // refinement stops.
  int licIterations() const { return licIterations_; }
  static constexpr int licStillIterations() { return kLicStillIterations; }
  QString glDescription() const { return description_; }

 signals:
  // A click that did not move the camera: the ray from the eye through the point (LPS mm).
  void rayPicked(const Eigen::Vector3d& originLps, const Eigen::Vector3d& directionLps);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  QSize sizeHint() const override { return {480, 400}; }

 private:
  void rebuildScene(bool refit);
  // The flow texture's vectors and speeds on every mesh, for the current frame.
  void addSurfaceVelocity();
  // The still frame in a style other than Phong and Gooch; null when it failed. The flow
  // texture refines itself: each call carries on from the last, and asks for another paint
  // until it has kLicStillIterations.
  QImage renderNonOpaque(int width, int height, const glm::vec3& background);
  void drawTriad();

  std::shared_ptr<const pipeline::CorrectionResult> correction_;
  std::shared_ptr<const pipeline::SegmentationResult> segmentation_;
  std::shared_ptr<const pipeline::AnalysisResult> analysis_;
  int frame_ = 0;
  render::Scene scene_;
  render::Camera camera_;
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  QString description_;
  QString error_;  // why there is no renderer
  TriangleMesh highlight_;
  int selectedTrack_ = 0;
  std::optional<Eigen::Vector3d> cursor_;
  QPointF lastMouse_;
  QPointF pressedAt_;
  bool cameraGiven_ = false;
  bool dragging_ = false;
  bool playing_ = false;
  bool busy_ = false;
  render::DisplayStyle style_ = render::DisplayStyle::Smart;
  render::DisplayStyle drawn_ = render::DisplayStyle::Phong;
  // The flow texture: diffusion steps per paint, and where a still view stops refining.
  static constexpr int kLicStepIterations = 20;
  static constexpr int kLicStillIterations = 300;
  float licSpeedHigh_ = 1.0f;  // cm/s: the colour map's top, the 99th percentile of the speeds
  int licIterations_ = 0;      // of the texture on screen
};

}  // namespace flowlens::workstation
