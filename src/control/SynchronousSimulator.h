// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once
// One of ViSP's threaded arm simulators (vpSimulatorViper850, vpSimulatorAfma6: a
// vpRobotWireFrameSimulator) stepped deterministically: headless, in constant sampling time
// mode, each velocity command moves the arm by exactly one sampling time, and the command
// returns once the simulator's thread has applied it.
//
// What ViSP 3.5 lacks: its simulator thread applies a command some time after setVelocity
// returns and tells no one; a position read too early is the old one, and a command sent
// before the last was applied is applied twice. The wait reads the thread's own flags.

#include <thread>

#include <vservo/control/VpRobotActuator.h>

namespace vservo {

template <class Simulator>
class SynchronousSimulator final : public Simulator {
public:
  SynchronousSimulator() : Simulator(false) { this->setConstantSamplingTimeMode(true); }
  SynchronousSimulator(const SynchronousSimulator &) = delete;
  SynchronousSimulator &operator=(const SynchronousSimulator &) = delete;

  /// The sampling time set to each command's duration before it, the wait for it after.
  VpRobotActuator::Timing timing()
  {
    return {[this](double duration) { this->setSamplingTime(duration); }, [this](double) { wait_until_applied(); }};
  }

private:
  // The thread clears setVelocityCalled when it takes a command and stamps tcur at the top of
  // each of its cycles; the second stamp after the flag cleared comes after the command's
  // position was stored, however the thread's two stores are ordered.
  void wait_until_applied()
  {
    const auto pause = [] { std::this_thread::sleep_for(std::chrono::microseconds(200)); };
    while (read(this->setVelocityCalled))
      pause();
    for (int stamps = 0; stamps < 2; ++stamps) {
      const double stamp = read(this->tcur);
      while (read(this->tcur) == stamp)
        pause();
    }
  }

  template <class T>
  static T read(const T &shared)
  {
    return *static_cast<const volatile T *>(&shared);
  }
};

}  // namespace vservo
