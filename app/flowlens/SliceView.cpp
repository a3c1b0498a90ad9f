#include "SliceView.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "PlaneFlowView.h"
#include "SlicePainting.h"
#include "flowlens/render/Palette.h"

namespace flowlens::workstation {
namespace {

// Ctrl and the wheel: this much closer per notch, from the fitted slice to 16 times closer.
constexpr double kZoomPerNotch = 1.25, kMinZoom = 1.0, kMaxZoom = 16.0;
constexpr double kPlaneHandlePixels = 8.0;  // how near a press must be to a plane's handle
constexpr double kClickPixels = 3.0;        // a right press and release nearer than this is a click

// The round speed (1, 2 or 5 times a power of ten) at or above `speed`, cm/s.
double roundedUp(double speed) {
  if (!(speed > 0.0)) return 100.0;
  const double decade = std::pow(10.0, std::floor(std::log10(speed)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= speed) return m * decade;
  return 10.0 * decade;
}

}  // namespace

QString quantityName(SliceQuantity q) {
  return QString::fromStdString(review::sliceQuantityName(q));
}

QString overlayName(VelocityOverlay overlay) {
  switch (overlay) {
    case VelocityOverlay::None:
      return "no velocity overlay";
    case VelocityOverlay::Arrows:
      return "in-plane velocity arrows";
    case VelocityOverlay::ThroughPlane:
      return "through-plane velocity colour";
  }
  return {};
}

SliceView::SliceView(SliceOrientation orientation, QWidget* parent)
    : QWidget(parent), orientation_(orientation) {
  setObjectName(QString::fromStdString(sliceOrientationName(orientation)));
  setMinimumSize(160, 160);
  setMouseTracking(false);
}

void SliceView::setImported(std::shared_ptr<const FlowSeries> imported) {
  if (imported == imported_) return;  // the window the reader set stays
  imported_ = std::move(imported);
  windowValid_ = false;
  rebuild();
}

std::shared_ptr<const FlowSeries> SliceView::study() const {
  return correction_ ? correction_->series : imported_;
}

review::SliceSources SliceView::sources() const {
  return review::sliceSources(study().get(), segmentation_.get(), analysis_.get());
}

void SliceView::setResults(std::shared_ptr<const pipeline::CorrectionResult> correction,
                           std::shared_ptr<const pipeline::SegmentationResult> segmentation,
                           std::shared_ptr<const pipeline::AnalysisResult> analysis) {
  // New results get the automatic window; the same ones again keep the window the reader set.
  if (correction != correction_ || segmentation != segmentation_ || analysis != analysis_)
    windowValid_ = false;
  correction_ = std::move(correction);
  segmentation_ = std::move(segmentation);
  analysis_ = std::move(analysis);
  rebuild();
}

void SliceView::setFrame(int frame) {
  frame_ = frame;
  rebuild();
}

void SliceView::setCursorLps(const Eigen::Vector3d& lps) {
  cursor_ = lps;
  rebuild();
}

void SliceView::setHighlight(const review::DegreeOfInterest& doi) {
  highlight_ = doi;
  rebuild();
}

void SliceView::setPlanes(const std::vector<pipeline::MeasurementPlaneParameters>& planes,
                          int selected) {
  planes_ = planes;
  selectedPlane_ = selected;
  rebuild();
}

void SliceView::updatePlaneChords() {
  planeChords_.clear();
  selectedChord_.reset();
  if (image_.isNull()) return;
  for (std::size_t i = 0; i < planes_.size(); ++i) {
    const auto chord = pipeline::diskTrace(planes_[i], slice_);
    if (!chord) continue;
    planeChords_.push_back({static_cast<int>(i), chord->first, chord->second});
    if (static_cast<int>(i) == selectedPlane_) selectedChord_ = chord;
  }
}

// The largest vessel speed over the cycle (the analysis' per-frame peaks), else the VENC.
double SliceView::cyclePeakSpeedCmS() const {
  double peak = 0.0;
  if (analysis_)
    for (const auto& f : analysis_->flow) peak = std::max(peak, f.peakVelocityCmS);
  return peak > 0.0 ? peak : vencCmS_;
}

void SliceView::resizeEvent(QResizeEvent*) {
  if (overlay_ == VelocityOverlay::Arrows) rebuild();  // the arrows' spacing is on screen
}

void SliceView::setOverlay(VelocityOverlay overlay) {
  overlay_ = overlay;
  rebuild();
}

void SliceView::setWindow(double low, double high) {
  low_ = low;
  high_ = std::max(high, low + 1e-6);
  windowValid_ = true;
  rebuild();
}

void SliceView::resetWindow() {
  windowValid_ = false;
  rebuild();
}

void SliceView::setQuantity(SliceQuantity quantity) {
  quantity_ = quantity;
  windowValid_ = false;
  rebuild();
}

// The three views show the same quantity of the same results: the window of the last one
// computed is kept for the others.
std::pair<double, double> SliceView::cycleWindow() const {
  // Weak pointers keep the results' control blocks, so a later result at a freed one's
  // address is not taken for it.
  struct Cached {
    std::weak_ptr<const FlowSeries> study;
    std::weak_ptr<const pipeline::SegmentationResult> segmentation;
    std::weak_ptr<const pipeline::AnalysisResult> analysis;
    SliceQuantity quantity = SliceQuantity::Magnitude;
    std::pair<double, double> window{0.0, 1.0};
  };
  const auto same = [](const auto& weak, const auto& shared) {
    return !weak.owner_before(shared) && !shared.owner_before(weak);
  };
  static Cached cached;
  const auto shown = study();
  // The velocity windows follow the segmentation (the vessel sets them); the criteria the
  // analysis.
  if (!cached.study.expired() && same(cached.study, shown) &&
      same(cached.segmentation, segmentation_) && same(cached.analysis, analysis_) &&
      cached.quantity == quantity_)
    return cached.window;
  cached = {shown, segmentation_, analysis_, quantity_,
            review::defaultWindow(quantity_, sources())};
  return cached.window;
}

void SliceView::rebuild() {
  dirty_ = true;
  update();
}

void SliceView::ensureBuilt() const {
  // Building is what the const accessors see, not a change of the view's state.
  if (dirty_) const_cast<SliceView*>(this)->build();
}

void SliceView::build() {
  dirty_ = false;
  image_ = QImage();
  contour_.clear();
  contourPixels_ = 0;
  const auto shown = study();
  if (!shown) {
    update();
    return;
  }
  const VolumeGeometry& g = shown->geometry;
  slice_ = slicePlane(g, orientation_, cursor_);
  const std::vector<float> volume =
      review::quantityFrame(quantity_, sources(), static_cast<std::size_t>(std::max(frame_, 0)));
  if (volume.size() != g.voxelCount()) {
    update();
    return;
  }
  std::vector<float> values = sampleSlice(g, volume.data(), slice_);
  // The vessel mask at the pixels (nearest voxel).
  const std::vector<std::int64_t> nearest = nearestVoxels(g, slice_);
  std::vector<std::uint8_t> inside(values.size(), 0);
  if (segmentation_) {
    const auto& mask = segmentation_->segmentation.mask;
    for (std::size_t p = 0; p < nearest.size(); ++p)
      if (nearest[p] >= 0 && mask[static_cast<std::size_t>(nearest[p])]) {
        inside[p] = 1;
        ++contourPixels_;
      }
  }
  // The criteria live in the vessel only (0 outside): shown there, black elsewhere, and their
  // range is the vessel's.
  if (review::inVesselOnly(quantity_))
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!inside[i]) values[i] = std::numeric_limits<float>::quiet_NaN();
  // A signed quantity gets the diverging map, unless the through-plane overlay needs it: then
  // the quantity is grey (-high black, +high white), so that each colour map has one meaning
  // and its own bar.
  signed_ = review::isSigned(quantity_);
  diverging_ = signed_ && overlay_ != VelocityOverlay::ThroughPlane;
  if (!windowValid_) {
    std::tie(low_, high_) = cycleWindow();
    windowValid_ = true;
  }
  image_ = QImage(slice_.width, slice_.height, QImage::Format_RGB32);
  for (int row = 0; row < slice_.height; ++row) {
    for (int column = 0; column < slice_.width; ++column) {
      const float v = values[static_cast<std::size_t>(row) * slice_.width + column];
      QRgb colour = qRgb(0, 0, 0);
      if (std::isfinite(v)) {
        if (diverging_) {
          colour = divergingColour(v / high_);
        } else {
          const double low = signed_ ? -high_ : low_;
          const int grey = static_cast<int>(
              std::lround(255.0 * std::clamp((v - low) / (high_ - low), 0.0, 1.0)));
          colour = qRgb(grey, grey, grey);
        }
      }
      image_.setPixel(column, row, colour);
    }
  }
  // The degree-of-interest voxels (nearest voxel of each pixel), in the frame they are of.
  highlightedPixels_ = 0;
  if (!highlight_.empty() && highlight_.frame == static_cast<std::size_t>(frame_)) {
    const QRgb selection = qRgb(static_cast<int>(255 * render::kSelectionColour.r),
                                static_cast<int>(255 * render::kSelectionColour.g),
                                static_cast<int>(255 * render::kSelectionColour.b));
    for (std::size_t p = 0; p < nearest.size(); ++p) {
      if (nearest[p] < 0) continue;
      const auto v = static_cast<std::uint32_t>(nearest[p]);
      if (std::binary_search(highlight_.voxels.begin(), highlight_.voxels.end(), v)) {
        image_.setPixel(static_cast<int>(p % static_cast<std::size_t>(slice_.width)),
                        static_cast<int>(p / static_cast<std::size_t>(slice_.width)), selection);
        ++highlightedPixels_;
      }
    }
  }
  // The velocity overlay, in the vessel.
  arrows_.clear();
  if (overlay_ != VelocityOverlay::None && segmentation_) {
    const FlowSeries& s = *shown;
    const auto f = static_cast<std::size_t>(std::clamp(frame_, 0, int(s.frameCount()) - 1));
    const auto& v = s.velocityCmS[f];
    const SliceVelocity velocity =
        sampleSliceVelocity(g, {v[0].data(), v[1].data(), v[2].data()}, slice_);
    vencCmS_ = 0.0;
    for (const auto& axis : s.encoding) vencCmS_ = std::max(vencCmS_, axis.vencCmS);
    if (vencCmS_ <= 0.0) vencCmS_ = 100.0;  // no VENC known: a round scale
    // An arrow every 16 screen pixels or so, a cell long at the cycle's peak speed.
    const double screenPerSlicePixel =
        zoom_ * std::min(width() / double(slice_.width), height() / double(slice_.height));
    const int step = std::max(2, static_cast<int>(std::lround(16.0 / screenPerSlicePixel)));
    arrowCellMm_ = step * slice_.pixelMm;
    arrowScaleCmS_ = roundedUp(cyclePeakSpeedCmS());
    for (int row = 0; row < slice_.height; ++row)
      for (int column = 0; column < slice_.width; ++column) {
        const std::size_t p = static_cast<std::size_t>(row) * slice_.width + column;
        if (!inside[p] || std::isnan(velocity.right[p])) continue;
        if (overlay_ == VelocityOverlay::ThroughPlane) {
          const QColor under = image_.pixelColor(column, row);
          const QColor over(divergingColour(-velocity.away[p] / vencCmS_));
          image_.setPixelColor(
              column, row,
              QColor((under.red() + 3 * over.red()) / 4, (under.green() + 3 * over.green()) / 4,
                     (under.blue() + 3 * over.blue()) / 4));
        } else if (column % step == step / 2 && row % step == step / 2) {
          const QPointF half =
              0.5 * step / arrowScaleCmS_ * QPointF(velocity.right[p], velocity.down[p]);
          arrows_.push_back(QLineF(QPointF(column, row) - half, QPointF(column, row) + half));
        }
      }
  }
  // The contour runs along pixel edges where the mask changes.
  auto at = [&](int column, int row) {
    return column >= 0 && row >= 0 && column < slice_.width && row < slice_.height &&
           inside[static_cast<std::size_t>(row) * slice_.width + column];
  };
  for (int row = 0; row <= slice_.height; ++row)
    for (int column = 0; column <= slice_.width; ++column) {
      if (at(column, row) != at(column - 1, row))
        contour_.push_back(QLineF(column - 0.5, row - 0.5, column - 0.5, row + 0.5));
      if (at(column, row) != at(column, row - 1))
        contour_.push_back(QLineF(column - 0.5, row - 0.5, column + 0.5, row - 0.5));
    }
  updatePlaneChords();
  update();
}

QTransform SliceView::sliceToWidget() const {
  if (image_.isNull()) return {};
  const double scale =
      zoom_ * std::min(width() / double(image_.width()), height() / double(image_.height()));
  const double dx = (width() - scale * image_.width()) / 2.0 + pan_.x();
  const double dy = (height() - scale * image_.height()) / 2.0 + pan_.y();
  // Slice pixel centres are at integer coordinates; the image's pixel (0, 0) spans -0.5 .. 0.5.
  return QTransform(scale, 0, 0, scale, dx + 0.5 * scale, dy + 0.5 * scale);
}

QPointF SliceView::widgetPointOf(const Eigen::Vector3d& lps) const {
  ensureBuilt();
  const Eigen::Vector2d p = slice_.pixelOf(lps);
  return sliceToWidget().map(QPointF(p.x(), p.y()));
}

void SliceView::paintEvent(QPaintEvent*) {
  ensureBuilt();
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  if (image_.isNull()) {
    painter.setPen(Qt::gray);
    painter.drawText(rect(), Qt::AlignCenter,
                     study() ? "no " + quantityName(quantity_) + " yet" : "no case open");
    return;
  }
  const QTransform toWidget = sliceToWidget();
  painter.save();
  painter.setTransform(toWidget);
  painter.drawImage(QRectF(-0.5, -0.5, image_.width(), image_.height()), image_);
  QPen contourPen(QColor(255, 200, 0));
  contourPen.setCosmetic(true);
  contourPen.setWidthF(1.5);
  painter.setPen(contourPen);
  painter.drawLines(contour_.data(), static_cast<int>(contour_.size()));
  painter.restore();

  if (!arrows_.empty()) {
    // Lime on a dark outline, so that they show on bright lumen and dark tissue alike.
    std::vector<QLineF> strokes;
    for (const QLineF& a : arrows_) {
      const QLineF shaft = toWidget.map(a);
      strokes.push_back(shaft);
      if (shaft.length() < 3.0) continue;
      // The head: two short strokes back from the tip.
      const QPointF back =
          (shaft.p1() - shaft.p2()) / shaft.length() * std::min(5.0, shaft.length() / 2);
      const QPointF across(-back.y() * 0.5, back.x() * 0.5);
      strokes.emplace_back(shaft.p2(), shaft.p2() + back + across);
      strokes.emplace_back(shaft.p2(), shaft.p2() + back - across);
    }
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(QColor(0, 0, 0, 200), 3.2, Qt::SolidLine, Qt::RoundCap));
    painter.drawLines(strokes.data(), static_cast<int>(strokes.size()));
    painter.setPen(QPen(QColor(190, 255, 60), 1.4, Qt::SolidLine, Qt::RoundCap));
    painter.drawLines(strokes.data(), static_cast<int>(strokes.size()));
    painter.setRenderHint(QPainter::Antialiasing, false);
  }
  for (const Chord& chord : planeChords_) {
    const bool selected = chord.plane == selectedPlane_;
    painter.setPen(QPen(planeColour(chord.plane), selected ? 2.5 : 1.5));
    QPointF from = widgetPointOf(chord.from), to = widgetPointOf(chord.to);
    if (selected && turning_) {  // the chord follows the handle while it is dragged
      const QPointF centre = 0.5 * (from + to);
      const QLineF arm(centre, turning_->p2());
      const double half = 0.5 * QLineF(from, to).length();
      const QPointF unit = (arm.p2() - arm.p1()) / std::max(arm.length(), 1e-9);
      from = centre - half * unit;
      to = centre + half * unit;
    }
    painter.drawLine(from, to);
    if (!selected) continue;
    painter.setBrush(planeColour(chord.plane));
    painter.setPen(QPen(Qt::black, 1));
    for (const QPointF& end : {from, to})
      painter.drawEllipse(end, kPlaneHandlePixels * 0.6, kPlaneHandlePixels * 0.6);
    painter.setBrush(Qt::NoBrush);
  }
  if (drawing_) {
    painter.setPen(QPen(planeColour(static_cast<int>(planes_.size())), 2, Qt::DashLine));
    painter.drawLine(*drawing_);
  }

  const QPointF c = widgetPointOf(cursor_);
  painter.setPen(QPen(
      QColor::fromRgbF(render::kCursorColour.r, render::kCursorColour.g, render::kCursorColour.b),
      1));
  painter.drawLine(QPointF(c.x() - 10, c.y()), QPointF(c.x() + 10, c.y()));
  painter.drawLine(QPointF(c.x(), c.y() - 10), QPointF(c.x(), c.y() + 10));

  // Patient directions at the edges.
  const auto labels = slice_.edgeLabels();
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  painter.setPen(Qt::white);
  // The colour bars keep the right 30 pixels (44 with the overlay's).
  const bool overlayBar = overlay_ == VelocityOverlay::ThroughPlane;
  const QRect r = rect().adjusted(6, 4, overlayBar ? -48 : -34, -4);
  painter.drawText(r, Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(labels[0]));
  painter.drawText(r, Qt::AlignRight | Qt::AlignVCenter, QString::fromStdString(labels[1]));
  painter.drawText(r, Qt::AlignTop | Qt::AlignHCenter, QString::fromStdString(labels[2]));
  painter.drawText(r, Qt::AlignBottom | Qt::AlignHCenter, QString::fromStdString(labels[3]));
  painter.drawText(r, Qt::AlignTop | Qt::AlignLeft,
                   QString::fromStdString(sliceOrientationName(orientation_)) + " · " +
                       quantityName(quantity_) + " · frame " + QString::number(frame_));

  // Scale bar (bottom left) in mm.
  const double mmPerWidgetPixel = slice_.pixelMm / toWidget.m11();
  const double barMm = scaleBarMm(width() * mmPerWidgetPixel);
  const double barPixels = barMm / mmPerWidgetPixel;
  const QPointF start(12, height() - 24);
  painter.setPen(QPen(Qt::white, 2));
  painter.drawLine(start, start + QPointF(barPixels, 0));
  painter.drawText(QPointF(start.x(), start.y() - 4), QString::number(barMm) + " mm");

  // What the overlay's arrows or colours mean, right of the bottom direction letter (elided
  // where the view is too narrow; the whole of it is the view's tooltip).
  QString legend;
  if (overlay_ == VelocityOverlay::Arrows)
    legend = QString("arrow %1 mm = %2 cm/s in plane")
                 .arg(arrowCellMm_, 0, 'f', 0)
                 .arg(arrowScaleCmS_, 0, 'f', 0);
  if (overlayBar)
    legend =
        QString("red: towards you (%1), blue: away (%2)")
            .arg(oppositeDirection(slice_.awayLabel()), QString::fromStdString(slice_.awayLabel()));
  setToolTip(legend);
  if (!legend.isEmpty()) {
    const QFontMetrics metrics(painter.font());
    const double from = 0.5 * width() + 14.0, to = r.right();
    painter.drawText(QRectF(from, height() - 20, to - from, 16), Qt::AlignRight,
                     metrics.elidedText(legend, Qt::ElideRight, static_cast<int>(to - from)));
  }
  // Colour bar (right edge) with its range in units.
  const QRectF bar(width() - 22, 30, 10, height() - 70);
  for (int y = 0; y < static_cast<int>(bar.height()); ++y) {
    const double t = 1.0 - y / bar.height();
    const QColor colour = diverging_ ? QColor(divergingColour(2.0 * t - 1.0))
                                     : QColor::fromRgbF(float(t), float(t), float(t));
    painter.setPen(colour);
    painter.drawLine(QPointF(bar.left(), bar.top() + y), QPointF(bar.right(), bar.top() + y));
  }
  painter.setPen(Qt::white);
  painter.drawText(QRectF(0, bar.top() - 18, width() - 6, 16), Qt::AlignRight,
                   QString::number(high_, 'g', 3));
  painter.drawText(QRectF(0, bar.bottom() + 2, width() - 6, 16), Qt::AlignRight,
                   QString::number(signed_ ? -high_ : low_, 'g', 3));
  if (!overlayBar) return;
  // The through-plane overlay's own bar, left of the quantity's: towards the viewer at the top,
  // full at the VENC; its unit between them.
  const QRectF through(bar.left() - 14, bar.top(), 8, bar.height());
  for (int y = 0; y < static_cast<int>(through.height()); ++y) {
    painter.setPen(QColor(divergingColour(1.0 - 2.0 * y / through.height())));
    painter.drawLine(QPointF(through.left(), through.top() + y),
                     QPointF(through.right(), through.top() + y));
  }
  painter.setPen(Qt::white);
  const QRectF beside(0, through.top(), through.left() - 3, through.height());
  painter.drawText(beside, Qt::AlignRight | Qt::AlignTop, QString("+%1").arg(vencCmS_, 0, 'f', 0));
  painter.drawText(beside, Qt::AlignRight | Qt::AlignBottom,
                   QString("-%1").arg(vencCmS_, 0, 'f', 0));
  painter.drawText(beside.translated(0, painter.fontMetrics().height()),
                   Qt::AlignRight | Qt::AlignTop, "cm/s");
}

Eigen::Vector3d SliceView::lpsAtWidget(const QPointF& point) const {
  const QPointF p = sliceToWidget().inverted().map(point);
  return slice_.lpsAt(p.x(), p.y());
}

void SliceView::mousePressEvent(QMouseEvent* event) {
  ensureBuilt();
  if (image_.isNull()) return;
  const bool shift = event->modifiers().testFlag(Qt::ShiftModifier);
  const bool control = event->modifiers().testFlag(Qt::ControlModifier);
  if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && shift))
    windowing_ = event->position();
  else if (event->button() == Qt::LeftButton && control)
    panning_ = event->position();
  else if (event->button() == Qt::LeftButton && onPlaneHandle(event->position()))
    turning_ = QLineF(event->position(), event->position());
  else if (event->button() == Qt::LeftButton)
    emit cursorPicked(lpsAtWidget(event->position()));
  if (event->button() == Qt::RightButton) drawing_ = QLineF(event->position(), event->position());
}

void SliceView::mouseMoveEvent(QMouseEvent* event) {
  ensureBuilt();
  if (panning_) {
    pan_ += event->position() - *panning_;
    panning_ = event->position();
    update();
    return;
  }
  if (windowing_) {
    // Right widens the window (x2 per 140 pixels), up raises the level (a window per 300).
    const QPointF d = event->position() - *windowing_;
    windowing_ = event->position();
    const double width = (high_ - low_) * std::exp(d.x() * std::log(2.0) / 140.0);
    const double level = 0.5 * (low_ + high_) - d.y() * (high_ - low_) / 300.0;
    if (diverging_)
      setWindow(-0.5 * width, 0.5 * width);  // symmetric about 0
    else
      setWindow(level - 0.5 * width, level + 0.5 * width);
    emit windowDragged(low_, high_);
    return;
  }
  if (turning_) {
    turning_->setP2(event->position());
    update();
    return;
  }
  if (!drawing_) return;
  drawing_->setP2(event->position());
  update();
}

bool SliceView::onPlaneHandle(const QPointF& point) const {
  if (!selectedChord_) return false;
  for (const auto& end : {selectedChord_->first, selectedChord_->second}) {
    const QPointF d = widgetPointOf(end) - point;
    if (std::hypot(d.x(), d.y()) <= kPlaneHandlePixels) return true;
  }
  return false;
}

void SliceView::mouseDoubleClickEvent(QMouseEvent*) {
  resetWindow();
  ensureBuilt();  // the automatic window, for linked views
  emit windowDragged(low_, high_);
}

void SliceView::setZoom(double zoom, const QPointF& about) {
  ensureBuilt();
  if (image_.isNull()) return;
  // The slice point under `about` stays there.
  const QPointF at = sliceToWidget().inverted().map(about);
  zoom_ = std::clamp(zoom, kMinZoom, kMaxZoom);
  pan_ = QPointF();
  pan_ = about - sliceToWidget().map(at);
  rebuild();  // the arrows' spacing is on screen
}

void SliceView::resetView() {
  zoom_ = 1.0;
  pan_ = QPointF();
  rebuild();
}

void SliceView::wheelEvent(QWheelEvent* event) {
  ensureBuilt();
  if (image_.isNull()) return;
  const double notches = event->angleDelta().y() / 120.0;
  if (event->modifiers().testFlag(Qt::ControlModifier)) {
    setZoom(zoom_ * std::pow(kZoomPerNotch, notches), event->position());
  } else {
    // Forward: the next slice away from the viewer, one voxel (the slice's pixel) further.
    const int steps = static_cast<int>(std::lround(notches));
    if (steps != 0) emit cursorPicked(cursor_ + steps * slice_.pixelMm * slice_.awayLps());
  }
  event->accept();
}

void SliceView::mouseReleaseEvent(QMouseEvent* event) {
  ensureBuilt();
  windowing_.reset();
  panning_.reset();
  if (turning_ && event->button() == Qt::LeftButton) {
    const QLineF drag = *turning_;
    turning_.reset();
    update();
    if (drag.length() >= 1.0)
      emit planeHandleDragged(selectedPlane_, slice_.awayLps(), lpsAtWidget(drag.p1()),
                              lpsAtWidget(drag.p2()));
    return;
  }
  if (!drawing_ || event->button() != Qt::RightButton) return;
  const QLineF line = *drawing_;
  drawing_.reset();
  update();
  if (line.length() < kClickPixels)  // a click, not a line: the view's window menu
    emit windowMenuRequested(mapToGlobal(line.p1().toPoint()));
  else
    emit lineDrawn(lpsAtWidget(line.p1()), lpsAtWidget(line.p2()));
}

}  // namespace flowlens::workstation
