// Scene's inside: its data (one copyable SceneData), its two renderers and the
// figure's parts, rebuilt at the first frame after a change. Shared by
// scene.cpp (the public calls) and scene_assembly.cpp (the parts and the frame
// loop). Internal to rotavg::render.
#pragma once

#include <vtkCallbackCommand.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "outlier_crosses.hpp"
#include "rotavg/render/scene.hpp"
#include "scene_data.hpp"
#include "scene_part.hpp"
#include "text_lines.hpp"
#include "vector_overlay.hpp"
#include "vector_text.hpp"
#include "world_parts.hpp"

namespace rotavg::render {

struct Scene::Impl {
  detail::SceneData data;

  vtkNew<vtkRenderer> renderer;
  // Layer 1, the same camera, its own depth buffer: the parts drawn over the
  // rest (ScenePart::in_front).
  vtkNew<vtkRenderer> front;
  vtkNew<vtkCallbackCommand> on_start;
  bool dirty = true;

  // The figure's parts in drawing order, and three of them by name.
  std::vector<std::unique_ptr<detail::ScenePart>> parts;
  detail::Cloud* cloud = nullptr;             // picked
  detail::Cloud* dimmed = nullptr;            // the samples left out (set_included)
  detail::OutlierCrosses* crosses = nullptr;  // thinned while moving, as the cloud
  bool moving = false;                        // the camera moves (set_moving)
  detail::TextLines* results_text = nullptr;  // the camera makes room for it
  vtkNew<detail::VectorOverlay> vectors;      // the parts' shapes, in vector export
  // Text re-encoded while a PDF or EPS is written, and restored after.
  std::map<vtkTextActor*, std::pair<std::string, std::string>> encoded;  // original, encoded

  Impl();
  // A window may still hold the renderer: it must not call back into us.
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  template <class Part>
  Part* add(std::unique_ptr<Part> part) {
    Part* raw = part.get();
    parts.push_back(std::move(part));
    return raw;
  }

  // The parts anew from the data, in drawing order.
  void rebuild();
  // Before every frame (the renderer's StartEvent): rebuild if dirty, place
  // the camera, lay every part out.
  void prepare_frame();
  void encode_texts(detail::TextEncoding encoding);
};

}  // namespace rotavg::render
