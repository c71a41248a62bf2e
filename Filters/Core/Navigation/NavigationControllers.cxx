// SPDX-License-Identifier: BSD-3-Clause
#include "NavigationControllers.h"

#include "PredictiveController.h"

#include <cmath>

namespace mrnav
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

class OpenLoopController final : public NavigationController
{
public:
  explicit OpenLoopController(const Vector3& gradient)
    : Gradient(gradient)
  {
  }
  Vector3 Command(double, const TrackedPosition&) override { return this->Gradient; }

private:
  Vector3 Gradient;
};

class SeedPIDController final : public NavigationController
{
public:
  SeedPIDController(
    const NavigationPath& path, const PeriodicFlow& flow, const NavigationModel& model, double updateInterval)
    : Path(path)
    , Flow(flow)
    , Model(model)
    , Interval(updateInterval)
    , Stokes(6.0 * Pi * model.Options().BloodViscosity * model.SphereRadius())
  {
  }

  Vector3 Command(double t, const TrackedPosition& seen) override
  {
    const NavigationOptions& o = this->Model.Options();
    const Vector3 measured = seen.Valid ? seen.Position : this->Path.PointAt(0);
    const NavigationPath::Location target = this->Path.Locate(measured, this->Hint);
    this->Hint = target.Segment;
    this->Setpoint = this->Model.SeedSetpointSpeed(target.Curvature) * target.Tangent;
    const Vector3 error = seen.Velocity - this->Setpoint + o.Kr * (measured - target.Point);
    if (this->First)
    {
      this->PreviousError = error; // no derivative kick at start-up
      this->First = false;
    }
    const Vector3 proportional = -o.Kp * error;
    const Vector3 candidateIntegral = this->Integral - error * this->Interval * o.Ki;
    const Vector3 derivative = -o.Kd * (error - this->PreviousError) / this->Interval;
    this->PreviousError = error;
    const Vector3 w = this->Model.BloodVelocity(this->Flow.At(t), target, measured) - this->Setpoint;
    const Vector3 feedforward = -this->Model.Drag(w, target.Radius) - this->Model.Weight();
    const Vector3 force = this->Stokes * (proportional + candidateIntegral + derivative) + feedforward;
    const double moment = this->Model.Moment();
    const Vector3 wanted = moment > 0.0 ? Vector3(force / moment) : Vector3::Zero(); // seed eq (12)
    for (int axis = 0; axis < 3; ++axis)
    {
      const bool saturated = std::abs(wanted[axis]) > o.MaxGradient[axis];
      // Conditional integration: no wind-up while this axis is saturated.
      if (!saturated ||
        std::signbit(candidateIntegral[axis] - this->Integral[axis]) != std::signbit(wanted[axis]))
      {
        this->Integral[axis] = candidateIntegral[axis];
      }
    }
    return wanted.cwiseMax(-o.MaxGradient).cwiseMin(o.MaxGradient);
  }

private:
  const NavigationPath& Path;
  const PeriodicFlow& Flow;
  const NavigationModel& Model;
  double Interval, Stokes;
  Vector3 Integral = Vector3::Zero(), PreviousError = Vector3::Zero();
  bool First = true;
  std::size_t Hint = 0;
};
} // namespace

std::unique_ptr<NavigationController> MakeController(const NavigationPath& path, const PeriodicFlow& flow,
  const NavigationModel& model, double updateInterval, double pushInterval)
{
  switch (model.Options().Controller)
  {
    case ControllerMode::OpenLoop:
      return std::make_unique<OpenLoopController>(model.Options().ConstantGradient);
    case ControllerMode::SeedPID:
      return std::make_unique<SeedPIDController>(path, flow, model, updateInterval);
    default:
      return MakePredictiveController(path, flow, model, updateInterval, pushInterval);
  }
}

} // namespace mrnav
