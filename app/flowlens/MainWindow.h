#pragma once
// The workstation's window: linked views in docks (3D, axial, coronal, sagittal), the parameter
// panel with Run and Cancel, one cursor and one time for all views, cine playback, and the
// case's progress in the status bar. It only wires: the work is in modules/ and CaseController.

#include <Eigen/Dense>
#include <QFutureWatcher>
#include <QMainWindow>
#include <QTemporaryDir>
#include <QTimer>
#include <memory>
#include <optional>

#include "CaseController.h"
#include "flowlens/analysis/ParticleTraces.h"
#include "flowlens/core/PatientSlice.h"
#include "flowlens/pipeline/CasePressure.h"
#include "flowlens/report/CaseReport.h"
#include "flowlens/review/DegreeOfInterest.h"
#include "flowlens/review/EditHistory.h"
#include "flowlens/review/ReviewSession.h"

class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QSlider;

namespace flowlens::workstation {

class CohortView;
class CrossSectionView;
class CurvesView;
class CutawayPanel;
class ParameterPanel;
class PlaneFlowView;
class PodSpectrumView;
class ScatterPlot;
class SliceView;
class View3D;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a DICOM folder or an exported study (not yet run).
  void openCase(const QString& input);
  // The study opened is read (its images show) or could not be (the reason stays in sight).
  void studyRead(bool ok, const QString& message);
  // The cursor's voxel and its values, in the cursor bar.
  void showReadout();
  QString readoutText() const;
  QAction* playAction() const { return playAction_; }
  // A cohort folder's tables in a window of their own (nullptr, with why in the status bar, when
  // the folder holds none); a double click on a case opens it here.
  CohortView* openCohort(const QString& folder);
  // The case report (docs/reports.md) of the case as run, with the 3D view as shown, into
  // `htmlFile`: the case files are exported to a scratch folder off the GUI thread first;
  // reportExported() follows.
  void exportReport(const QString& htmlFile);
  // The review's state, and a saved one brought back (its case opened and run if it is not the
  // one open, its frame set once the case has one).
  review::ReviewSession session() const;
  void restoreSession(const review::ReviewSession& session);
  // The session into `file`, with ".flowlens.json" added when its name lacks it (the Open
  // dialog lists only those); false with the reason in the status bar.
  bool writeSessionFile(const QString& file);

  CaseController& controller() { return controller_; }
  View3D* view3d() const { return view3d_; }
  CurvesView* curves() const { return curves_; }
  PlaneFlowView* planeFlow() const { return planeFlow_; }
  CrossSectionView* crossSection() const { return crossSection_; }
  PodSpectrumView* podSpectrum() const { return pod_; }
  // The review's measurement planes and the one selected (-1: none).
  const std::vector<pipeline::MeasurementPlaneParameters>& planes() const { return state_.planes; }
  int selectedPlane() const { return state_.selectedPlane; }
  void selectPlane(int index);
  ScatterPlot* scatterPlot() const { return scatter_; }
  CutawayPanel* cutawayPanel() const { return cutaways_; }
  SliceView* sliceView(SliceOrientation orientation) const;
  ParameterPanel* parameterPanel() const { return panel_; }
  QSlider* timeSlider() const { return time_; }
  QProgressBar* progressBar() const { return progressBar_; }
  int frame() const;
  // Hides who the case is of in the window, its title and screenshots.
  void setAnonymised(bool anonymised);
  bool anonymised() const { return anonymised_; }
  QString patientBanner() const;
  // What the mouse does in each view (Help > Mouse), and every shortcut under its menu's name
  // (Help > Keyboard shortcuts).
  QString mouseHelp() const;
  QString keyboardShortcutsHelp() const;
  // A view (or the whole window) as shown, saved as PNG atomically; false with the reason in
  // the status bar.
  bool writeScreenshot(QWidget* what, const QString& file);
  const Eigen::Vector3d& cursorLps() const { return state_.cursorLps; }
  // The vortex track picked in the 3D view (0: none), which lights up in every view and frame.
  int selectedTrack() const { return state_.selectedTrack; }

 public slots:
  // Edit > Undo and Redo: cursor, planes, parameters, selection and cutaways.
  void undo();
  void redo();
  void run();
  void setFrame(int frame);
  void setCursorLps(const Eigen::Vector3d& lps);
  // Adds a measurement plane across a line drawn in `view` (forward along the net flow).
  void placePlane(const SliceView* view, const Eigen::Vector3d& fromLps,
                  const Eigen::Vector3d& toLps);
  // Adds the plane perpendicular to the vessel at the cursor (review/CrossSection.h).
  void placePerpendicularPlane();
  // The planes' table and curves as CSV (review/PlaneTable.h): `file` and its _curves beside it.
  bool exportPlaneTable(const QString& file);

 signals:
  void reportExported(bool ok, const QString& message);  // the file, or what went wrong

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildMenus();
  void showResults();
  // The planes in the slices, the table and curves, and the selected one in the cross-section.
  void showPlanes();
  // The planes' pathlines (pipeline::planePathlines on the latest results) traced off the GUI
  // thread and drawn in the 3D view while View > Pathlines is on; cleared when it is off.
  void tracePathlines();
  // The vessel wall's shear stress on new results (pipeline::caseWallShear), computed off the
  // GUI thread for the flow texture's wall shear colourings.
  void computeWallShear();
  // The traced pathlines in the 3D view: whole, or as particles at the frame's time.
  void showPathlines();
  void computePressureDrops();
  void connectPlaneViews();
  void raisePanelOf(QWidget* content);  // the dock tab that holds it comes to the front
  struct PlaneResults {
    std::shared_ptr<const pipeline::CorrectionResult> correction;
    std::shared_ptr<const pipeline::SegmentationResult> segmentation;
    std::shared_ptr<const pipeline::AnalysisResult> analysis;
  };
  // The results a new plane is placed on, or none (the status bar then says to run the case).
  std::optional<PlaneResults> planeResults();
  void editPlane(int index, const pipeline::MeasurementPlaneParameters& plane,
                 const std::string& how);
  void renamePlane(int index, const QString& name);
  void turnPlane(int index, const Eigen::Vector3d& axisLps, const Eigen::Vector3d& fromLps,
                 const Eigen::Vector3d& toLps);
  void outlinePlane(int index);
  void choosePlaneTableFile();
  void pickVortex(const Eigen::Vector3d& originLps, const Eigen::Vector3d& directionLps);
  void showSelection();  // the picked track's voxels in this frame, or the brushed ones
  review::DegreeOfInterest selectionShown() const;  // what showSelection shows
  void restoreSelection();                          // a restored session's, once its analysis is in
  void rememberRecent(const QString& input);
  void refreshRecentMenu();
  void chooseStudyFolder();
  void openBuiltInPhantom();
  void phantomWritten();
  void saveSessionAs();
  void saveScreenshot(QWidget* what);
  void exportCaseFiles();
  void chooseReportFile();
  void chooseCohortFolder();
  // Edits of the review state go through the undo history (review/EditHistory.h): applyEdit
  // records and shows one, recordEdit records one a widget has already shown (made on the
  // review as it was `before`), showEdited shows the history's fields (cursor, planes,
  // parameters, selection, cutaways) of a state.
  void applyEdit(const review::Edit& edit);
  void recordEdit(review::ReviewSession before, const review::Edit& edit);
  void showEdited(const review::ReviewSession& state);
  void updateEditActions();
  // The window presets of the slices' quantity, each setting `views`, and the link toggle.
  void addWindowPresets(QMenu* menu, const std::vector<SliceView*>& views);
  // The panel set to `parameters` (not an edit); shownParameters_ follows.
  void showParameters(const pipeline::CaseParameters& parameters);
  void writeReport(bool exported, const QString& message);
  void reportRendered();
  void finishReport(const QString& error);  // "" when written
  void showCaseIdentity();                  // the title and the patient banner
  void openSession();

  CaseController controller_;
  View3D* view3d_ = nullptr;
  CurvesView* curves_ = nullptr;
  PlaneFlowView* planeFlow_ = nullptr;
  CrossSectionView* crossSection_ = nullptr;
  PodSpectrumView* pod_ = nullptr;
  // What the reader's edits set (review/EditHistory.h): the cursor (LPS mm), the measurement
  // planes and the selection (a picked track, or the box brushed_ came from). session() adds what
  // the widgets hold (parameters, frame, quantity, camera, layout).
  review::ReviewSession state_;
  review::DegreeOfInterest brushed_;
  review::EditHistory history_;
  bool showingEdit_ = false;  // a state is being put on the widgets: nothing to record
  pipeline::CaseParameters shownParameters_;  // the panel's, as of the last edit or set
  QAction* undoAction_ = nullptr;
  QAction* linkWindows_ = nullptr;  // one window for the three slice views
  QAction* redoAction_ = nullptr;
  TriangleMesh brushedSurface_;
  std::shared_ptr<const pipeline::AnalysisResult> shownAnalysis_;  // what the selection is of
  ScatterPlot* scatter_ = nullptr;
  CutawayPanel* cutaways_ = nullptr;
  SliceView* slices_[3] = {nullptr, nullptr, nullptr};
  ParameterPanel* panel_ = nullptr;
  QSlider* time_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QLabel* readout_ = nullptr;
  QAction* playAction_ = nullptr;
  QComboBox* quantity_ = nullptr;
  QComboBox* overlay_ = nullptr;
  QProgressBar* progressBar_ = nullptr;
  QLabel* stageLabel_ = nullptr;
  QLabel* warningLabel_ = nullptr;
  QLabel* banner_ = nullptr;
  QWidget* keptParameters_ = nullptr;  // the notice that edited parameters were kept on open
  QAction* anonymiseAction_ = nullptr;
  bool anonymised_ = false;
  QAction* openPhantomAction_ = nullptr;
  QFutureWatcher<QString> phantomWriter_;
  QPushButton* cancelButton_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QTimer cine_;
  // A report being made: its file, the 3D view's image, the scratch folder of the case files and
  // the case exported there.
  struct PendingReport {
    QString file;
    QByteArray png;
    std::unique_ptr<QTemporaryDir> scratch;
    QString caseDirectory;
  };
  std::optional<PendingReport> pendingReport_;
  // The report's pictures (report/CaseReportRenders.h), or why none could be made.
  struct RenderedReport {
    std::vector<report::ReportImage> images;
    QString error;
  };
  QFutureWatcher<RenderedReport> reportRenderer_;
  QAction* pathlinesAction_ = nullptr;
  QFutureWatcher<analysis::TracePolylines> pathlineTracer_;  // a newer trace replaces an older
  analysis::TracePolylines tracedPathlines_;                 // the latest trace's
  QAction* particlesAction_ = nullptr;
  QAction* fromSelectionAction_ = nullptr;
  QFutureWatcher<std::shared_ptr<const analysis::WallShear>> wallShearComputer_;
  std::shared_ptr<const pipeline::AnalysisResult> wallShearOf_;  // what it was computed on
  pipeline::WallShearInputs wallShearInputs_;                    // and with
  // The pressure drops between the planes (measured off the GUI thread as the planes change) and
  // the planes' summary they are shown under; a newer request's number supersedes older ones.
  QFutureWatcher<std::pair<int, std::vector<pipeline::PressureDrop>>> pressureComputer_;
  int pressureRequest_ = 0;
  QString planesSummary_;
  bool cursorPlaced_ = false;
  int pendingFrame_ = -1;
  bool restoringCutaways_ = false;  // the pending selection's session brings its cutaways
  std::optional<review::ReviewSession>
      pendingSelection_;  // a restored session's frame, set when the case has frames
};

}  // namespace flowlens::workstation
