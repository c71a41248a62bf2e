// SPDX-License-Identifier: BSD-3-Clause
#include "NavigationPredictor.h"

#include "NavigationFeatures.h"

#include <xgboost/c_api.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mrnav
{
namespace
{
const std::array<const char*, 5> Roles = { "CleanArrival", "TimeToTarget", "TimeToTargetSpread", "RMSError",
  "RMSErrorSpread" };

// The feature that the time model's factor multiplies: the speed plan's time.
std::size_t PlannedTimeIndex()
{
  const std::vector<std::string>& names = NavigationFeatureNames();
  return std::find(names.begin(), names.end(), "PlannedTimeS") - names.begin();
}

// XGBoost's last error, its first line (the rest is its stack trace).
std::string LastError()
{
  const std::string message = XGBGetLastError();
  return message.substr(0, message.find('\n'));
}

void Check(int status, const std::string& what)
{
  if (status != 0)
  {
    throw std::runtime_error(what + ": " + LastError());
  }
}

std::string Attribute(BoosterHandle booster, const char* key)
{
  const char* value = nullptr;
  int found = 0;
  Check(XGBoosterGetAttr(booster, key, &value, &found), "reading a model attribute");
  return found && value ? value : "";
}
} // namespace

struct NavigationPredictor::Boosters
{
  std::array<BoosterHandle, 5> Handles{};
  ~Boosters()
  {
    for (BoosterHandle h : this->Handles)
    {
      if (h)
      {
        XGBoosterFree(h);
      }
    }
  }
};

NavigationPredictor::NavigationPredictor(const std::string& directory)
  : Models(std::make_unique<Boosters>())
{
  const std::vector<std::string>& names = NavigationFeatureNames();
  for (std::size_t k = 0; k < Roles.size(); ++k)
  {
    const std::string file = directory + "/" + Roles[k] + ".json";
    if (!std::ifstream(file).good())
    {
      throw std::invalid_argument("the predictor model " + file +
        " is missing: set ModelDirectory to a folder written by train_predictor.py (empty: the bundled "
        "model).");
    }
    BoosterHandle& h = this->Models->Handles[k];
    Check(XGBoosterCreate(nullptr, 0, &h), "creating a booster");
    if (XGBoosterLoadModel(h, file.c_str()) != 0)
    {
      throw std::invalid_argument(file +
        " is not an XGBoost model; point ModelDirectory at a folder written " +
        "by train_predictor.py (XGBoost: " + LastError() + ").");
    }
    bst_ulong count = 0;
    const char** features = nullptr;
    Check(XGBoosterGetStrFeatureInfo(h, "feature_name", &count, &features), "reading the feature names");
    const bool sameFeatures = count == names.size() &&
      std::equal(
        names.begin(), names.end(), features, [](const std::string& a, const char* b) { return a == b; });
    // The time is predicted as a factor on the speed plan's time (train_predictor.py).
    const bool knownTarget = Roles[k] != std::string("TimeToTarget") ||
      Attribute(h, "mrnav_target") == "log(TimeToTargetS / PlannedTimeS)";
    if (Attribute(h, "mrnav_role") != Roles[k] || !sameFeatures || !knownTarget)
    {
      throw std::invalid_argument(file + " is not a Navigation Predictor " + Roles[k] +
        " model of this MRNav (its role, features or target differ): retrain with "
        "scripts/train-predictor.sh.");
    }
  }
  // The conditions' ranges, then the path's (its length, curvature, torsion, lumen): the trees
  // answer a query beyond either as their nearest leaf, so both are refused alike.
  for (const char* key : { "mrnav_condition_ranges", "mrnav_path_ranges" })
  {
    const std::string attribute = Attribute(this->Models->Handles[0], key);
    if (attribute.empty())
    {
      throw std::invalid_argument(directory + "/CleanArrival.json records no " + key +
        " (a model of an earlier MRNav): retrain with scripts/train-predictor.sh.");
    }
    std::istringstream ranges(attribute);
    for (std::string entry; std::getline(ranges, entry, ';');)
    {
      Range r;
      std::istringstream fields(entry);
      fields >> r.Name >> r.Low >> r.High;
      const auto it = std::find(names.begin(), names.end(), r.Name);
      if (!fields || it == names.end() || !(r.Low <= r.High))
      {
        throw std::invalid_argument(directory + "/CleanArrival.json has a damaged training range '" + entry +
          "' in " + key + ": retrain with scripts/train-predictor.sh.");
      }
      r.Index = static_cast<std::size_t>(it - names.begin());
      this->Ranges.push_back(r);
    }
  }
}

NavigationPredictor::~NavigationPredictor() = default;

std::string NavigationPredictor::OutsideTrainingRanges(
  const std::vector<double>& features, double* excess) const
{
  return this->Outside(features, excess, false);
}

std::string NavigationPredictor::OutsideTrainingRanges(const NavigationPath& path, double* excess) const
{
  return this->Outside(NavigationPathFeatures(path), excess, true); // NaN: a feature of the conditions
}

std::string NavigationPredictor::Outside(
  const std::vector<double>& features, double* excess, bool skipUnknown) const
{
  std::ostringstream s;
  double largest = 0.0;
  for (const Range& r : this->Ranges)
  {
    const double v = features.at(r.Index);
    if (skipUnknown && std::isnan(v))
    {
      continue;
    }
    const double slack = 1e-9 * std::max(1.0, std::abs(r.High - r.Low));
    if (v < r.Low - slack || v > r.High + slack || !std::isfinite(v))
    {
      const double by = std::isfinite(v) ? std::max(r.Low - v, v - r.High) : INFINITY;
      largest = std::max(largest, r.High > r.Low ? by / (r.High - r.Low) : INFINITY);
      s << (s.tellp() > 0 ? "; " : "") << r.Name << " " << v << " lies outside the training range [" << r.Low
        << ", " << r.High << "]";
    }
  }
  if (excess)
  {
    *excess = largest;
  }
  return s.str();
}

std::vector<NavigationPrediction> NavigationPredictor::Predict(
  const std::vector<std::vector<double>>& rows, bool withContributions) const
{
  std::vector<NavigationPrediction> out(rows.size());
  if (rows.empty())
  {
    return out;
  }
  const std::size_t columns = NavigationFeatureNames().size();
  std::vector<float> data;
  data.reserve(rows.size() * columns);
  for (const auto& row : rows)
  {
    if (row.size() != columns)
    {
      throw std::invalid_argument(
        "a feature row has " + std::to_string(row.size()) + " values, not " + std::to_string(columns) + ".");
    }
    data.insert(data.end(), row.begin(), row.end());
  }
  DMatrixHandle matrix = nullptr;
  Check(
    XGDMatrixCreateFromMat(data.data(), rows.size(), columns, NAN, &matrix), "building the feature matrix");
  struct Free
  {
    DMatrixHandle M;
    ~Free() { XGDMatrixFree(this->M); }
  } freed{ matrix };
  auto predict = [&](std::size_t model, int type, std::size_t width)
  {
    const std::string config = "{\"type\": " + std::to_string(type) +
      ", \"training\": false, \"iteration_begin\": 0, \"iteration_end\": 0, \"strict_shape\": false}";
    const bst_ulong* shape = nullptr;
    bst_ulong dimension = 0;
    const float* result = nullptr;
    Check(XGBoosterPredictFromDMatrix(
            this->Models->Handles[model], matrix, config.c_str(), &shape, &dimension, &result),
      std::string("predicting with ") + Roles[model]);
    return std::vector<double>(result, result + rows.size() * width);
  };
  const std::vector<double> clean = predict(0, 0, 1);
  const std::vector<double> contributions =
    withContributions ? predict(0, 2, columns + 1) : std::vector<double>();
  const std::vector<double> time = predict(1, 0, 1), timeSpread = predict(2, 0, 1);
  const std::vector<double> rms = predict(3, 0, 1), rmsSpread = predict(4, 0, 1);
  const std::size_t planned = PlannedTimeIndex();
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    NavigationPrediction& p = out[i];
    p.CleanArrivalProbability = clean[i];
    p.TimeToTarget = std::exp(time[i]) * rows[i][planned];
    p.TimeToTargetSpread = std::exp(std::max(0.0, timeSpread[i]));
    p.RMSError = std::exp(rms[i]);
    p.RMSErrorSpread = std::exp(std::max(0.0, rmsSpread[i]));
    if (withContributions)
    {
      p.Contributions.assign(
        contributions.begin() + i * (columns + 1), contributions.begin() + (i + 1) * (columns + 1));
      const auto lowest =
        std::min_element(p.Contributions.begin(), p.Contributions.end() - 1); // not the bias
      p.LimitedMostBy = NavigationFeatureNames()[lowest - p.Contributions.begin()];
    }
  }
  return out;
}

} // namespace mrnav
