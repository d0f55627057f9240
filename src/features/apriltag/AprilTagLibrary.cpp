// SPDX-License-Identifier: GPL-2.0-or-later
#include <vservo/features/apriltag/AprilTagLibrary.h>

#include <stdexcept>

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>
#include <apriltag/tagCircle49h12.h>
#include <apriltag/tagCustom48h12.h>
#include <apriltag/tagStandard41h12.h>
#include <apriltag/tagStandard52h13.h>

namespace vservo {
namespace {

struct FamilyFunctions {
  const char *name;
  apriltag_family_t *(*create)();
  void (*destroy)(apriltag_family_t *);
};

const FamilyFunctions kFamilies[] = {
    {"36h11", tag36h11_create, tag36h11_destroy},
    {"25h9", tag25h9_create, tag25h9_destroy},
    {"16h5", tag16h5_create, tag16h5_destroy},
    {"circle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
    {"circle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
    {"custom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
    {"standard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
    {"standard52h13", tagStandard52h13_create, tagStandard52h13_destroy},
};

}  // namespace

struct AprilTagLibraryDetector::Handles {
  const FamilyFunctions *functions = nullptr;
  apriltag_family_t *family = nullptr;
  apriltag_detector_t *detector = nullptr;
};

bool visp_detects_family(const std::string &family)
{
  return family == "36h11" || family == "25h9" || family == "16h5" || family == "circle21h7";
}

AprilTagLibraryDetector::AprilTagLibraryDetector(const std::string &family, double decimation, int threads)
    : handles_(new Handles)
{
  for (const FamilyFunctions &f : kFamilies)
    if (family == f.name)
      handles_->functions = &f;
  if (!handles_->functions) {
    delete handles_;
    throw std::invalid_argument("unknown AprilTag family '" + family + "'");
  }
  handles_->family = handles_->functions->create();
  handles_->detector = apriltag_detector_create();
  // Corrected bits: 2 (the library's default, which ViSP uses) for the small families; 1
  // for the big ones (41 bits and more), whose decoding table holds every code with every
  // combination of up to that many flipped bits: for 2 bits, too large to build at start-up.
  apriltag_detector_add_family_bits(handles_->detector, handles_->family, handles_->family->nbits >= 41 ? 1 : 2);
  handles_->detector->quad_decimate = static_cast<float>(decimation);
  handles_->detector->nthreads = threads;
}

void AprilTagLibraryDetector::set_decimation(double decimation)
{
  handles_->detector->quad_decimate = static_cast<float>(decimation);
}

AprilTagLibraryDetector::~AprilTagLibraryDetector()
{
  apriltag_detector_destroy(handles_->detector);
  handles_->functions->destroy(handles_->family);
  delete handles_;
}

std::vector<DecodedTag> AprilTagLibraryDetector::detect(const cv::Mat &grey) const
{
  CV_Assert(grey.type() == CV_8UC1);
  image_u8_t image{grey.cols, grey.rows, static_cast<int32_t>(grey.step[0]), const_cast<uint8_t *>(grey.ptr<uint8_t>())};
  zarray_t *detections = apriltag_detector_detect(handles_->detector, &image);
  std::vector<DecodedTag> tags;
  for (int k = 0; k < zarray_size(detections); ++k) {
    apriltag_detection_t *d = nullptr;
    zarray_get(detections, k, &d);
    DecodedTag tag;
    tag.id = d->id;
    for (int c = 0; c < 4; ++c)
      tag.corners[c] = cv::Point2d(d->p[c][0], d->p[c][1]);
    tag.centre = cv::Point2d(d->c[0], d->c[1]);
    tags.push_back(tag);
  }
  apriltag_detections_destroy(detections);
  return tags;
}

}  // namespace vservo
