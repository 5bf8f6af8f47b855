#pragma once

#include <cairo.h>

#include <functional>
#include <string>

/** A PNG read back with cairo, for the figure tests. */
namespace actpoly::testing {

struct PngPixels {
  bool ok = false;  ///< cairo read the file as a PNG
  int width = 0, height = 0;
  /** How many pixels satisfy keep(red, green, blue). */
  int count = 0;
};

inline PngPixels ReadPng(const std::string& path, const std::function<bool(int r, int g, int b)>& keep) {
  PngPixels png;
  cairo_surface_t* image = cairo_image_surface_create_from_png(path.c_str());
  png.ok = cairo_surface_status(image) == CAIRO_STATUS_SUCCESS;
  if (png.ok) {
    png.width = cairo_image_surface_get_width(image);
    png.height = cairo_image_surface_get_height(image);
    const unsigned char* data = cairo_image_surface_get_data(image);
    const int stride = cairo_image_surface_get_stride(image);
    for (int y = 0; y < png.height; ++y) {
      for (int x = 0; x < png.width; ++x) {
        const unsigned char* p = data + y * stride + 4 * x;  // B, G, R, A
        png.count += keep(p[2], p[1], p[0]) ? 1 : 0;
      }
    }
  }
  cairo_surface_destroy(image);
  return png;
}

}  // namespace actpoly::testing
