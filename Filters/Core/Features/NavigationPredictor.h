// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: the Navigation Predictor, XGBoost's gradient-boosted trees trained on
// MRNav's own simulations (Testing/Predictor/train_predictor.py), evaluated through XGBoost's C
// API (VTK-free; a library of its own, MRNavPredictor, so that the core does not need XGBoost).
//
// A model directory holds five boosters: CleanArrival (the probability of arriving with no wall
// contact and no corridor violation), TimeToTarget and RMSError (the log of the time over the
// features' PlannedTimeS, the release's wait and the speed plan's time, and log mm, fitted on the
// runs that arrive) and their Spread models (the absolute error of those in log units, fitted on
// folds they did not see). Each booster carries its role, the conditions' and the path features'
// training ranges as attributes, and the feature names of NavigationFeatureNames().
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace mrnav
{
class NavigationPath;

struct NavigationPrediction
{
  double CleanArrivalProbability = 0.0;
  double TimeToTarget = 0.0, TimeToTargetSpread = 0.0; ///< s; the spread is a factor: exp(|log error|)
  double RMSError = 0.0, RMSErrorSpread = 0.0;         ///< mm; likewise
  /// Per feature, then the bias: what each adds to the log-odds of a clean arrival (XGBoost's
  /// contributions, which sum to the margin).
  std::vector<double> Contributions;
  /// With the contributions: the feature whose contribution is the lowest, what limits the path most.
  std::string LimitedMostBy;
};

class NavigationPredictor
{
public:
  /// Loads the five boosters of `directory`. Throws std::invalid_argument naming the file and the
  /// fix when one is missing, is not an XGBoost model, or is not a Navigation Predictor's model
  /// (its role, or features other than NavigationFeatureNames()).
  explicit NavigationPredictor(const std::string& directory);
  ~NavigationPredictor();
  NavigationPredictor(const NavigationPredictor&) = delete;
  NavigationPredictor& operator=(const NavigationPredictor&) = delete;

  /// Where the conditions or the path features of `features` lie outside the training ranges: ""
  /// inside; else one sentence naming each feature outside, its value and its range. `excess` (if
  /// given) is the largest distance outside, as a share of that feature's range.
  std::string OutsideTrainingRanges(const std::vector<double>& features, double* excess = nullptr) const;
  /// The same for the path's own features alone (NavigationPathFeatures): a path can be judged
  /// before the options are checked, which it may fail too (a 0.1 mm lumen, narrower than any sphere).
  std::string OutsideTrainingRanges(const NavigationPath& path, double* excess = nullptr) const;

  /// One prediction per row of features (NavigationFeatures), with the contributions if asked
  /// (XGBoost's TreeSHAP: about 30 times the cost of the predictions themselves). Throws
  /// std::runtime_error with XGBoost's message if it fails.
  std::vector<NavigationPrediction> Predict(
    const std::vector<std::vector<double>>& rows, bool contributions = true) const;

private:
  struct Boosters;
  std::unique_ptr<Boosters> Models;
  struct Range
  {
    std::string Name;
    std::size_t Index;
    double Low, High;
  };
  std::vector<Range> Ranges;
  std::string Outside(const std::vector<double>& features, double* excess, bool skipUnknown) const;
};

} // namespace mrnav
