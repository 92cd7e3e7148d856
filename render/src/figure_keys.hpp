// The figure's keys: the legend of methods and the colour bar. Built from
// 2-D text actors (GL2PS exports them as text) and flat rectangles that the
// vector overlay redraws as paths, so a vector figure carries no raster at
// all (VTK's vtkLegendBoxActor and vtkScalarBarActor reach GL2PS only as an
// image, and a two-line bar title as paths). Internal to rotavg::render.
#pragma once

#include <vtkActor2D.h>
#include <vtkLookupTable.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <memory>
#include <string>
#include <vector>

#include "rotavg/render/scene.hpp"
#include "scene_part.hpp"
#include "text_lines.hpp"
#include "vector_overlay.hpp"

class vtkRenderer;

namespace rotavg::render::detail {

using ScreenRect = VectorGeometry::ScreenRect;

// Rectangles drawn by one 2-D actor in the raster image, kept for the overlay.
class RectLayer {
 public:
  RectLayer();
  vtkActor2D* actor() const { return actor_; }
  void set(std::vector<ScreenRect> rects);
  const std::vector<ScreenRect>& rects() const { return rects_; }
  void add_to(VectorGeometry& out) const;  // the same rectangles, for the overlay

 private:
  vtkSmartPointer<vtkActor2D> actor_;
  std::vector<ScreenRect> rects_;
};

struct LegendEntry {
  std::string text;
  Rgb color;
  bool swatch = true;  // false: a note under the methods, wrapped to the box
};

// Methods and their colours in a box at the top right: a swatch, then the
// name; notes (swatch false) below them, in lines no wider than the entries.
class Legend : public ScenePart {
 public:
  explicit Legend(const std::vector<LegendEntry>& entries);
  std::vector<vtkProp*> props() const override;
  // The wanted text size, smaller if the longest entry would not fit.
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;
  // The rectangles (the overlay draws them in export); the text stays.
  void set_raster_visible(bool on) override { shapes_.actor()->SetVisibility(on); }
  void add_vector_geometry(VectorGeometry& out) const override { shapes_.add_to(out); }
  const RectLayer& shapes() const { return shapes_; }
  // The box's lower edge as of the last layout, display pixels.
  double bottom_px() const { return bottom_px_; }
  const ScreenBox& box() const { return box_; }
  void add_footprint(vtkRenderer*, std::vector<ScreenBox>& out) const override {
    out.push_back(box_);
  }

 private:
  std::vector<LegendEntry> entries_;
  std::vector<vtkSmartPointer<vtkTextActor>> texts_;
  RectLayer shapes_;
  double bottom_px_ = 0;
  ScreenBox box_{0, 0, 0, 0};
};

// A vertical colour bar at the bottom right: the lookup table's colours in
// bands, a label at each round tick to its left, the title above. The lookup
// table's range is the first to the last tick.
class ColorBar : public ScenePart {
 public:
  // `above`: the legend, laid out first, whose box the bar stays under (or null).
  ColorBar(vtkLookupTable* lut, const std::string& title, const std::vector<double>& ticks,
           const Legend* above = nullptr);
  std::vector<vtkProp*> props() const override;
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;
  // The bands (the overlay draws them in export) and the title's backdrop.
  void set_raster_visible(bool on) override;
  void add_vector_geometry(VectorGeometry& out) const override { shapes_.add_to(out); }
  const RectLayer& shapes() const { return shapes_; }
  void add_footprint(vtkRenderer* renderer, std::vector<ScreenBox>& out) const override;

 private:
  vtkSmartPointer<vtkLookupTable> lut_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
  std::unique_ptr<TextLines> title_;
  const Legend* above_;
  RectLayer shapes_;
  ScreenBox bar_{0, 0, 0, 0};  // the bands and their labels
};

}  // namespace rotavg::render::detail
