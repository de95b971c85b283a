// The paper's manifold figure: per affordance, a top-down view of the hemisphere of viewpoints
// around the task, each viewpoint marked by its manifold, the hemisphere coloured by manifold
// value. Plain data in, SVG out: the picture knows nothing of study files.
#pragma once

#include <string>
#include <vector>

namespace tava {

struct FigureViewpoint {
  double elevation = 0.0;  // radians up from the horizontal, task frame
  double azimuth = 0.0;    // radians counter-clockwise from the task heading
  int manifold = 0;        // the manifold's rank, 1 = best
  double value = 0.0;      // the viewpoint's own value |v|, shown in its label
};

struct FigureManifold {
  int rank = 0;
  double value = 0.0;  // mean |v| of its viewpoints; colours its region
};

struct ManifoldPanel {
  std::string title;  // e.g. the affordance
  std::vector<FigureViewpoint> viewpoints;
  std::vector<FigureManifold> manifolds;  // every rank a viewpoint names must be here
};

struct ManifoldFigureConfig {
  double panel_pixels = 440.0;  // diameter of each hemisphere disc
  int columns = 2;              // panels per row
  int raster_rings = 45;        // elevation steps of the colouring (2° each)
  int raster_sectors = 180;     // azimuth steps of the colouring (2° each)
  std::string title;            // drawn above the panels
};

// One panel per entry. Projection: azimuthal equidistant from the zenith, so the centre is
// straight above the task, the rim is the horizon and the distance from the rim grows with
// elevation (90° - elevation is the radius); the task heading (+x) points up the page and
// azimuth runs counter-clockwise, so left of the task (+y) is left on the page, as seen from
// above. Each point of the disc takes the colour of the manifold of the viewpoint nearest to
// it by angle on the sphere (viridis over the panel's manifold values, lower = darker =
// better), with thin lines where manifolds meet. Viewpoints below the horizon are drawn on
// the rim. Throws std::invalid_argument when a viewpoint names a manifold not in the panel.
std::string render_manifold_figure(const std::vector<ManifoldPanel>& panels,
                                   const ManifoldFigureConfig& config = {});

}  // namespace tava
