#include "CrossSectionView.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "PlaneFlowView.h"
#include "SlicePainting.h"
#include "flowlens/review/SliceQuantity.h"

namespace flowlens::workstation {
namespace {

constexpr double kHandlePixels = 7.0;      // how near a press must be to a contour point
constexpr double kDotSpacingPixels = 9.0;  // the outline's points are dotted from this apart
constexpr double kZoomPerNotch = 1.25, kMaxZoom = 8.0;
// The layout: the quantity's bar at the top, a line of text, and the side margins (labels and
// the colour bar), widget pixels.
constexpr double kBarPixels = 34.0, kLabelPixels = 16.0, kSidePixels = 64.0;

}  // namespace

CrossSectionView::CrossSectionView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(false);
  quantity_ = new QComboBox(this);
  quantity_->addItems({"through-plane velocity (cm/s)", "magnitude"});
  quantity_->setToolTip(
      "What the cross-section shows: the velocity through the plane (red: "
      "forward, blue: backward) or the magnitude image");
  connect(quantity_, &QComboBox::currentIndexChanged, this, [this] { rebuild(); });
  outline_ = new QPushButton("Outline the lumen", this);
  outline_->setToolTip("Find the lumen's contour on this plane again from the vessel segmentation");
  connect(outline_, &QPushButton::clicked, this, [this] {
    if (index_ >= 0) emit outlineRequested(index_);
  });
  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(0, 0, 0, 0);
  bar->addWidget(quantity_);
  bar->addWidget(outline_);
  bar->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(bar);
  layout->addStretch(1);
  setMinimumSize(200, 150);  // a 720-line screen leaves the tabbed panels about that much
  rebuild();
}

void CrossSectionView::setStudy(std::shared_ptr<const FlowSeries> study) {
  study_ = std::move(study);
  vencCmS_ = 0.0;
  if (study_)
    for (const auto& axis : study_->encoding) vencCmS_ = std::max(vencCmS_, axis.vencCmS);
  if (vencCmS_ <= 0.0) vencCmS_ = 100.0;  // no VENC known: a round scale
  rebuild();
}

void CrossSectionView::setPlane(const std::optional<pipeline::MeasurementPlaneParameters>& plane,
                                int index) {
  plane_ = plane;
  index_ = plane ? index : -1;
  contour_ = plane ? plane->lumenContourMm : std::vector<Eigen::Vector2d>{};
  dragged_ = -1;
  rebuild();
}

void CrossSectionView::setFrame(int frame) {
  frame_ = frame;
  rebuild();
}

bool CrossSectionView::showsVelocity() const { return quantity_->currentIndex() == 0; }

void CrossSectionView::setShowsVelocity(bool velocity) {
  quantity_->setCurrentIndex(velocity ? 0 : 1);
}

void CrossSectionView::rebuild() {
  image_ = QImage();
  outline_->setEnabled(plane_.has_value());
  if (study_ && plane_ && frame_ >= 0 && static_cast<std::size_t>(frame_) < study_->frameCount()) {
    const auto frame = static_cast<std::size_t>(frame_);
    grid_ = review::crossSectionGrid(*plane_, study_->geometry);
    const bool velocity = showsVelocity();
    const std::vector<float> values =
        velocity ? review::throughPlaneVelocityOnGrid(grid_, *study_, frame, plane_->normalLps)
                 : review::sampleOnGrid(grid_, study_->geometry, study_->magnitude[frame].data());
    const auto [low, high] =
        velocity ? std::pair{-vencCmS_, vencCmS_} : review::percentileWindow(values);
    image_ = QImage(grid_.sizePixels, grid_.sizePixels, QImage::Format_RGB32);
    for (int row = 0; row < grid_.sizePixels; ++row)
      for (int column = 0; column < grid_.sizePixels; ++column) {
        const float v = values[static_cast<std::size_t>(row) * grid_.sizePixels + column];
        QRgb colour = qRgb(40, 40, 40);  // outside the volume
        if (std::isfinite(v)) {
          if (velocity) {
            colour = divergingColour(v / high);
          } else {
            const int grey = static_cast<int>(
                std::lround(255.0 * std::clamp((v - low) / (high - low), 0.0, 1.0)));
            colour = qRgb(grey, grey, grey);
          }
        }
        image_.setPixel(column, row, colour);
      }
  }
  update();
}

QRectF CrossSectionView::imageRect() const {
  // Room for the quantity's bar and the top label above, the bottom label, scale bar and legend
  // below, the side labels and the colour bar beside.
  const double top = kBarPixels + kLabelPixels, bottom = 2 * kLabelPixels;
  const double side = std::max(10.0, std::min(width() - 2 * kSidePixels, height() - top - bottom));
  const double zoomed = zoom_ * side;
  return {0.5 * (width() - zoomed), top + 0.5 * (height() - top - bottom - zoomed), zoomed, zoomed};
}

QPointF CrossSectionView::widgetPointOf(const Eigen::Vector2d& p) const {
  if (grid_.sizePixels <= 0) return {};
  const Eigen::Vector2d pixel = grid_.pixelAt(p);
  const QRectF r = imageRect();
  const double scale = r.width() / grid_.sizePixels;
  return {r.left() + (pixel.x() + 0.5) * scale, r.top() + (pixel.y() + 0.5) * scale};
}

Eigen::Vector2d CrossSectionView::inPlaneAt(const QPointF& point) const {
  const QRectF r = imageRect();
  const double scale = r.width() / std::max(grid_.sizePixels, 1);
  return grid_.inPlaneAtPixel((point.x() - r.left()) / scale - 0.5,
                              (point.y() - r.top()) / scale - 0.5);
}

void CrossSectionView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), Qt::black);
  painter.setPen(Qt::white);
  if (image_.isNull()) {
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                     plane_ ? "the plane is measured once the analysis has run"
                            : "No plane selected: place one (P, or a right-button line in a "
                              "slice view) to see it face on here");
    return;
  }
  const QRectF r = imageRect();
  const QRectF view(0, kBarPixels, width(), height() - kBarPixels);
  painter.save();
  painter.setClipRect(view);
  painter.drawImage(r, image_);
  painter.setRenderHint(QPainter::Antialiasing);
  // The plane's disk: what a plane without a contour measures, within the vessel mask.
  const double mmToWidget = r.width() / (grid_.sizePixels * grid_.pixelMm);
  const QPointF centre = widgetPointOf(Eigen::Vector2d::Zero());
  painter.setPen(QPen(QColor(200, 200, 200), 1, Qt::DashLine));
  painter.drawEllipse(centre, plane_->radiusMm * mmToWidget, plane_->radiusMm * mmToWidget);
  const QColor colour = planeColour(index_);
  if (!contour_.empty()) {
    QPolygonF outline;
    for (const auto& p : contour_) outline << widgetPointOf(p);
    painter.setPen(QPen(Qt::black, 3.5));
    painter.drawPolygon(outline);
    painter.setPen(QPen(colour, 1.8));
    painter.drawPolygon(outline);
    // A dot on each point once they are far enough apart to be told apart (zoom in to see
    // them on a small picture; a press near the outline finds its nearest point either way).
    double perimeter = 0.0;
    for (int i = 0; i < outline.size(); ++i)
      perimeter += QLineF(outline[i], outline[(i + 1) % outline.size()]).length();
    if (perimeter / static_cast<double>(outline.size()) >= kDotSpacingPixels) {
      painter.setBrush(colour);
      painter.setPen(Qt::NoPen);
      for (const QPointF& p : outline) painter.drawEllipse(p, 2.2, 2.2);
      painter.setBrush(Qt::NoBrush);
    }
  }
  painter.restore();
  // The patient directions at the edges (outside the picture), a scale bar and the colour bar.
  painter.setPen(Qt::white);
  const QFontMetrics metrics(painter.font());
  const double middleY = r.center().y() + 0.5 * metrics.ascent();
  const QString right = QString::fromStdString(review::directionLabel(grid_.axes.u));
  const QString up = QString::fromStdString(review::directionLabel(grid_.axes.v));
  painter.drawText(
      QPointF(std::max(4.0, r.left() - 6 -
                                metrics.horizontalAdvance(oppositeDirection(right.toStdString()))),
              middleY),
      oppositeDirection(right.toStdString()));
  painter.drawText(QPointF(std::min(r.right() + 6, width() - kSidePixels + 4), middleY), right);
  painter.drawText(
      QPointF(0.5 * width() - 0.5 * metrics.horizontalAdvance(up), kBarPixels + metrics.ascent()),
      up);
  const QString down = oppositeDirection(up.toStdString());
  painter.drawText(
      QPointF(0.5 * width() - 0.5 * metrics.horizontalAdvance(down), height() - kLabelPixels - 2),
      down);
  const double barMm = scaleBarMm(std::max(r.width(), 0.5 * width()) / mmToWidget);
  const double barPixels = barMm * mmToWidget;
  painter.drawLine(QPointF(8, height() - 6), QPointF(8 + barPixels, height() - 6));
  painter.drawText(QPointF(8, height() - 9), QString("%1 mm").arg(barMm));
  const QString legend =
      QString::fromStdString(plane_->name) +
      (contour_.empty() ? ": the lumen is the vessel mask" : ": drag a point to edit the outline");
  painter.drawText(QPointF(width() - 6 - metrics.horizontalAdvance(legend), height() - 4), legend);
  // The colour bar: through-plane velocity from -VENC (backward, blue) to +VENC (forward, red),
  // or the magnitude's grey window.
  const QRectF bar(width() - 18, r.top() + 4, 10, std::max(20.0, r.height() - 8));
  for (int y = 0; y < static_cast<int>(bar.height()); ++y) {
    const double t = 1.0 - 2.0 * y / bar.height();  // +1 at the top
    const int grey = static_cast<int>(std::lround(127.5 * (t + 1)));
    const QColor c = showsVelocity() ? QColor(divergingColour(t)) : QColor(grey, grey, grey);
    painter.setPen(c);
    painter.drawLine(QPointF(bar.left(), bar.top() + y), QPointF(bar.right(), bar.top() + y));
  }
  painter.setPen(Qt::white);
  const QString high = showsVelocity() ? QString("+%1").arg(vencCmS_, 0, 'f', 0) : "high";
  const QString low = showsVelocity() ? QString("-%1").arg(vencCmS_, 0, 'f', 0) : "low";
  const QString unit = showsVelocity() ? "cm/s" : "";
  painter.drawText(
      QPointF(bar.left() - 4 - metrics.horizontalAdvance(high), bar.top() + metrics.ascent()),
      high);
  painter.drawText(QPointF(bar.left() - 4 - metrics.horizontalAdvance(low), bar.bottom()), low);
  painter.drawText(
      QPointF(bar.left() - 4 - metrics.horizontalAdvance(unit), bar.top() + 2 * metrics.height()),
      unit);
}

void CrossSectionView::mousePressEvent(QMouseEvent* event) {
  dragged_ = -1;
  if (event->button() != Qt::LeftButton) return;
  double nearest = kHandlePixels;
  for (std::size_t i = 0; i < contour_.size(); ++i) {
    const QPointF d = widgetPointOf(contour_[i]) - event->position();
    const double distance = std::hypot(d.x(), d.y());
    if (distance <= nearest) {
      nearest = distance;
      dragged_ = static_cast<int>(i);
    }
  }
}

void CrossSectionView::mouseMoveEvent(QMouseEvent* event) {
  if (dragged_ < 0) return;
  contour_[static_cast<std::size_t>(dragged_)] = inPlaneAt(event->position());
  update();
}

void CrossSectionView::mouseReleaseEvent(QMouseEvent* event) {
  if (dragged_ < 0) return;
  contour_[static_cast<std::size_t>(dragged_)] = inPlaneAt(event->position());
  dragged_ = -1;
  emit contourEdited(index_, contour_);
}

void CrossSectionView::wheelEvent(QWheelEvent* event) {
  if (!(event->modifiers() & Qt::ControlModifier)) return event->ignore();
  const double notches = event->angleDelta().y() / 120.0;
  zoom_ = std::clamp(zoom_ * std::pow(kZoomPerNotch, notches), 1.0, kMaxZoom);
  update();
}

}  // namespace flowlens::workstation
