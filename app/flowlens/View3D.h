#pragma once
// The 3D view: the vessel surface and the current frame's vortex surfaces (the primary
// criterion's, one colour per track), drawn by modules/render on the widget's own context, with
// an orientation triad (L, P, S), and the selection (a picked vortex or brushed voxels) in
// magenta. Drag to orbit, wheel to zoom, click to pick a vortex. Opaque shading goes straight
// into the widget's framebuffer. The other styles (smart transparency, the default at rest, and
// the flow texture) take tenths of a second a frame on a 2-core CPU, so a renderer on a thread
// of its own draws them (render/BackgroundRenderer.h): until its image of the current camera
// arrives the view shows the opaque stand-in, and while only the scene changed (time, cursor,
// selection) it keeps the last image up until the new one is in. While the camera moves the
// view draws opaque and returns to the style when the mouse is released.

#include <QOpenGLWidget>
#include <QPolygonF>
#include <memory>
#include <optional>
#include <vector>

#include "flowlens/analysis/SurfaceColour.h"
#include "flowlens/analysis/WallShearStress.h"
#include "flowlens/core/Polylines.h"
#include "flowlens/pipeline/CaseParameters.h"
#include "flowlens/pipeline/StageResults.h"
#include "flowlens/render/Annotations.h"
#include "flowlens/render/BackgroundRenderer.h"
#include "flowlens/render/Camera.h"
#include "flowlens/render/CutawayEditing.h"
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
  // Cutaways (render/Scene.h) through the surfaces that can be cut: the vessel, and the
  // vortices that are not of interest (docs/cutaways.md).
  // `cutLineWidthMm`: the cut lines' (0: none). Those from `editableFrom` on have handles:
  // drag the one at the centre to move the cutaway in the image's plane, the one on its rim
  // to scale it (render/CutawayEditing.h).
  void setCutaways(std::vector<render::Cutaway> cutaways, float cutLineWidthMm,
                   std::size_t editableFrom = SIZE_MAX);
  // Where cutaway `index`'s handles are on the widget (logical pixels).
  render::CutawayHandles handlesOf(std::size_t index) const;
  const std::vector<render::Cutaway>& cutaways() const { return cutaways_; }
  // The scene as drawn, with each mesh's degree of interest for the cutaway objective: the
  // selection (brushed voxels or the picked track) when there is one, else every vortex, is
  // wanted; the vessel is in the way.
  std::shared_ptr<const render::Scene> scene() const { return scene_; }
  // The measurement planes, each outlined (its lumen contour, else its disk) in its colour over
  // the picture, the selected one thicker and named.
  void setPlanes(const std::vector<pipeline::MeasurementPlaneParameters>& planes, int selected);
  // Where each plane's outline is on the widget (logical pixels), for tests.
  std::vector<QPolygonF> planeOutlines() const;
  // Pathlines drawn as tubes coloured by speed (review::addPathlines; `speedsCmS` one per
  // point), their legend beside the flow texture's; empty lines: none. `scaleSpeedsCmS` (if
  // given) sets the colour scale: the whole pathlines' speeds when these are their particles.
  void setPathlines(PolylineSet lines, std::vector<float> speedsCmS,
                    const std::vector<float>* scaleSpeedsCmS = nullptr);
  bool hasPathlines() const { return !pathlines_.lines.empty(); }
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
  // What colours the flow texture: the surface speed of the frame, when in the cycle it peaks,
  // the distance along each surface from the cursor, or the vessel wall's shear stress
  // (analysis/SurfaceColour.h).
  void setFlowColouring(analysis::SurfaceColouring colouring);
  // The vessel wall's shear stress on the results shown (computed off the GUI thread: until it
  // is here, a wall shear colouring leaves the wall grey).
  void setWallShear(std::shared_ptr<const analysis::WallShear> shear);
  const std::shared_ptr<const analysis::WallShear>& wallShear() const { return wallShear_; }
  bool hasWallShear() const { return wallShear_ != nullptr; }
  analysis::SurfaceColouring flowColouring() const { return colouring_; }
  // What the flow texture's colours mean ("speed from 0 (blue) to 87 (red) cm/s"), drawn in
  // the view's lower right corner; empty in the other styles.
  QString colourLegend() const;
  // While time plays (cine), the view draws opaque too (smart transparency takes about half a
  // second a frame on a 2-core CPU), except the flow texture, which then animates: a few
  // diffusion steps per frame carried over from the last.
  void setPlaying(bool playing);
  // While a run is on, too: on a 2-core CPU a still smart frame competing with the run for the
  // cores tripled the run (bench/gui_responsiveness).
  void setBusy(bool busy);
  render::DisplayStyle style() const { return style_; }
  // The style the last frame was drawn in (Phong while the camera moves, or when the chosen
  // style failed).
  render::DisplayStyle drawnStyle() const { return drawn_; }
  std::size_t meshCount() const { return scene_->meshes.size(); }
  // The background renderer is making the image of the current view and scene.
  bool stillFramePending() const;
  // The view as it is once the background renderer's image of it is in (the stand-in after
  // `timeoutMs`): screenshots and tests.
  QImage grabCurrentFrame(int timeoutMs = 60000);
  // The diffusion steps of the flow texture on screen (style lic), and where a still view's
  // refinement stops.
  int licIterations() const { return licIterations_; }
  static constexpr int licStillIterations() { return kLicStillIterations; }
  QString glDescription() const { return description_; }

 signals:
  // A click that did not move the camera: the ray from the eye through the point (LPS mm).
  void rayPicked(const Eigen::Vector3d& originLps, const Eigen::Vector3d& directionLps);
  // An image from the background renderer is in (and on screen at the next paint).
  void stillFrameArrived();
  // The camera moved, or the scene changed for another reason than its cutaways (time,
  // selection, results): what automatic cutaways follow.
  void viewChanged();
  // The user dragged a handle of cutaway `index` and let go (`resized`: its rim handle, else its
  // centre); it is drawn so already.
  void cutawayEdited(std::size_t index, const flowlens::render::Cutaway& cutaway, bool resized);

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  QSize sizeHint() const override { return {480, 400}; }

 private:
  // What a background image was drawn from: it fits the view while `view` is current, and
  // shows the current scene while `content` is too.
  struct StillKey {
    std::uint64_t view = 0, content = 0;
    int width = 0, height = 0;
    bool operator==(const StillKey&) const = default;
  };
  struct StillFrame {
    StillKey key;
    std::uint64_t job = 0;
    QImage image;  // null: the style failed (too many layers), the stand-in stays
    int licIterations = 0;
  };

  // The renderers go, with the context they were made on (also when Qt replaces it).
  void releaseGl();
  // The style needs the background renderer's image now: at rest, not opaque, something to
  // draw, and a background renderer.
  bool wantsStillFrame() const;
  void rebuildScene(bool refit);
  // The flow texture's vectors and colour values on every mesh of `scene`, for the current
  // frame.
  void addSurfaceVelocity(render::Scene& scene);
  void cameraChanged();
  // Asks the background renderer for the current view and scene, unless it was asked already.
  void requestStillFrame(int width, int height);
  // Gives it the job: the scene as it is now, in the current style. The flow texture carries
  // on from the renderer's last frame when that drew the same surfaces (progressive refinement,
  // animation).
  void submitStillJob(const StillKey& key);
  void takeStillFrame(StillFrame frame);
  void drawTriad();
  void drawPlanes();
  void drawHandles();
  void applyCutaways();  // cutaways_ into the scene shown
  // Its handles can be drawn and grabbed only then (zoomed inside the scene, it may be behind).
  bool inFrontOfEye(const render::Cutaway& cutaway) const;

  std::shared_ptr<const pipeline::CorrectionResult> correction_;
  std::shared_ptr<const pipeline::SegmentationResult> segmentation_;
  std::shared_ptr<const pipeline::AnalysisResult> analysis_;
  int frame_ = 0;
  std::shared_ptr<const render::Scene> scene_ = std::make_shared<render::Scene>();
  render::Camera camera_;
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::Renderer> renderer_;  // the opaque shading, on the widget's context
  QString description_;
  QString error_;  // why there is no renderer
  // The slow styles' renderer; null when it could not start (the view then stays opaque).
  std::unique_ptr<render::BackgroundRenderer> background_;
  std::uint64_t viewVersion_ = 0;      // camera and style
  std::uint64_t contentVersion_ = 0;   // the scene
  std::optional<StillKey> requested_;  // the newest key asked for
  std::uint64_t jobsSubmitted_ = 0, lastJobArrived_ = 0;
  StillFrame still_;  // the newest image that fits the view
  std::vector<render::Cutaway> cutaways_;
  float cutLineWidthMm_ = 0.0f;
  std::size_t editableFrom_ = SIZE_MAX;
  // A handle being dragged: which cutaway, as it was at the press, and whether it scales.
  struct HandleDrag {
    std::size_t index = 0;
    render::Cutaway start;
    bool resize = false;
  };
  std::optional<HandleDrag> handleDrag_;
  TriangleMesh highlight_;
  PolylineSet pathlines_;
  std::vector<float> pathlineSpeeds_;
  std::vector<float> pathlineScaleSpeeds_;              // empty: pathlineSpeeds_ set the scale
  std::optional<render::ColourLegend> pathlineLegend_;  // of the pathlines drawn
  int selectedTrack_ = 0;
  std::vector<pipeline::MeasurementPlaneParameters> planes_;
  int selectedPlane_ = -1;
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
  analysis::SurfaceColouring colouring_ = analysis::SurfaceColouring::Speed;
  std::shared_ptr<const analysis::WallShear> wallShear_;
  std::pair<float, float> colourRange_{0.0f, 1.0f};  // in the colouring's unit
  int licIterations_ = 0;                            // of the texture on screen
};

}  // namespace flowlens::workstation
