// Catalogue contact sheet — every catalogue object rendered once, alone, through the off-screen
// GL context: a model holds the objects (64 at most; long lists take several models) far apart on
// a dark floor, and a free MuJoCo camera looks at each from the front-left at 0.3–0.6 m (the
// object's distance from the eyes in the iCubWorld sets). Each view also gets the object's mask
// from MuJoCo's segmentation render, its coverage (fraction of the view) and its contrast against
// the floor, so a test can check that every object is visible and `icub-twin objects --sheet` can
// show the catalogue at a glance.
//
//   CatalogueSheet sheet = render_catalogue_sheet(ObjectCatalogue::builtin().in_set("icubworld1"));
//   cv::imwrite("catalogue.png", sheet.image);
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/objects/object_catalogue.hpp"

namespace icub::sim {

struct CatalogueSheetOptions {
  int tile = 96;                   // pixels per (square) view
  int columns = 8;                 // views per row of the sheet
  double azimuth_degrees = 200;    // MuJoCo free-camera azimuth (objects face +x)
  double elevation_degrees = -35;  // looking down, as the robot at a table
  double distance_per_size = 2.4;  // camera distance = this × the object's largest extent ...
  double min_distance = 0.3;       // ... clamped to [min_distance, max_distance] metres
  double max_distance = 0.6;
  std::uint64_t variation_seed = 0;  // 0 = catalogue look; else a seeded "day" look
  bool labels = true;                // print each object's name under its view on the sheet

  void check() const;  // throws icub::Error naming the field
};

struct ObjectView {
  std::string name;
  cv::Mat rgb;      // CV_8UC3 BGR, tile × tile, top row first
  cv::Mat mask;     // CV_8U, 255 where the pixel shows the object
  double coverage;  // fraction of the view covered by the object
  double contrast;  // L1 distance (0..765) between the object's and the floor's mean colours
};

struct CatalogueSheet {
  cv::Mat image;                  // the views on a grid, `columns` wide, white gaps
  std::vector<ObjectView> views;  // in the order of the objects given
};

// Throws icub::Error when the list is empty or the GL context cannot be made.
CatalogueSheet render_catalogue_sheet(const std::vector<const ObjectSpec*>& objects,
                                      const CatalogueSheetOptions& options = {});

}  // namespace icub::sim
