// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// The columns of the loop's CSV logs (ClosedLoopLog.h, TrackingLog.h, TargetLog.h): name, unit
// and meaning of each, from which the logs write their headers.

#include <vservo/io/CsvColumns.h>

namespace vservo {

CsvColumns servo_step_columns();      ///< servo's steps.csv
CsvColumns servo_summary_columns();   ///< servo's summary.csv
CsvColumns servo_limits_columns();    ///< servo's limits.csv
CsvColumns servo_point_columns();     ///< servo's servo_points.csv
CsvColumns joint_limit_columns();     ///< servo's joint_limits.csv
CsvColumns target_columns();          ///< targets.csv of servo and track
CsvColumns tracking_step_columns();   ///< track's steps.csv
CsvColumns tracking_summary_columns();  ///< track's summary.csv
CsvColumns sweep_columns();           ///< sweep's sweep.csv

}  // namespace vservo
