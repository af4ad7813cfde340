/// @file clock.h
/// An injected clock: tasks never read the system time themselves, so tests are deterministic.
#pragma once

namespace asm_executive
{
/// A source of time in seconds (any epoch; only differences matter).
class Clock
{
 public:
  virtual ~Clock() = default;
  /// The current time (s).
  virtual double now() const = 0;
};

/// A clock that moves only when told to (tests, simulation time).
class ManualClock : public Clock
{
 public:
  /// A clock at `start` seconds.
  explicit ManualClock(double start = 0.0) : now_(start) {}
  double now() const override { return now_; }
  /// Moves the clock forward by `dt` seconds.
  void advance(double dt) { now_ += dt; }
  /// Sets the time.
  void set(double t) { now_ = t; }

 private:
  double now_;
};

/// std::chrono::steady_clock in seconds.
class SteadyClock : public Clock
{
 public:
  double now() const override;
};

}  // namespace asm_executive
