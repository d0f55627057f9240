#include "robot/ImageJacobian.h"

#include <stdexcept>
#include <string>

namespace vservo {

vpMatrix point_image_jacobian(double u, double v, double z, double f)
{
  if (!(z > 0) || !(f > 0))
    throw std::invalid_argument("image Jacobian needs depth z > 0 and focal length f > 0, got z = " +
                                std::to_string(z) + ", f = " + std::to_string(f));
  vpMatrix J(2, 6);
  J[0][0] = -f / z;
  J[0][1] = 0;
  J[0][2] = u / z;
  J[0][3] = u * v / f;
  J[0][4] = -(f * f + u * u) / f;
  J[0][5] = v;
  J[1][0] = 0;
  J[1][1] = -f / z;
  J[1][2] = v / z;
  J[1][3] = (f * f + v * v) / f;
  J[1][4] = -u * v / f;
  J[1][5] = -u;
  return J;
}

}  // namespace vservo
