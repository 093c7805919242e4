#include "footfall/planning/foot_frame.hpp"

#include <cmath>

namespace footfall::planning {

bool SolesOverlap(const Footstep& a, const Footstep& b, double length, double width,
                  double clearance) {
  return SolesOverlap(a, Heading::Of(a.yaw), b, Heading::Of(b.yaw), length, width, clearance);
}

bool SolesOverlap(const Footstep& a, const Heading& ha, const Footstep& b, const Heading& hb,
                  double length, double width, double clearance) {
  // Separating-axis test of two rectangles; `a` grown by the clearance on every side
  // (a box around the exact rounded Minkowski sum, so slightly conservative at corners).
  const double ca = ha.c, sa = ha.s;
  const double cb = hb.c, sb = hb.s;
  const double ax[2][2] = {{ca, sa}, {-sa, ca}};  // a's x and y axes
  const double bx[2][2] = {{cb, sb}, {-sb, cb}};
  const double ea[2] = {0.5 * length + clearance, 0.5 * width + clearance};
  const double eb[2] = {0.5 * length, 0.5 * width};
  const double d[2] = {b.x - a.x, b.y - a.y};
  const double(*axes[4])[2] = {&ax[0], &ax[1], &bx[0], &bx[1]};
  for (const double(*u)[2] : axes) {
    const double ux = (*u)[0], uy = (*u)[1];
    const double dist = std::abs(d[0] * ux + d[1] * uy);
    const double ra = ea[0] * std::abs(ax[0][0] * ux + ax[0][1] * uy) +
                      ea[1] * std::abs(ax[1][0] * ux + ax[1][1] * uy);
    const double rb = eb[0] * std::abs(bx[0][0] * ux + bx[0][1] * uy) +
                      eb[1] * std::abs(bx[1][0] * ux + bx[1][1] * uy);
    if (dist > ra + rb) return false;
  }
  return true;
}

}  // namespace footfall::planning
