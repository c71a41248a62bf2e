// SPDX-License-Identifier: BSD-3-Clause
// The MRNav toolbar of the ParaView GUI: one button that builds the whole study pipeline on the
// active image with the defaults of `mrnav.study`, shows it, and opens the time series as line
// charts beside the 3-D view.
#ifndef pqMRNavStudyToolbar_h
#define pqMRNavStudyToolbar_h

#include <QToolBar>

class pqMRNavStudyToolbar : public QToolBar
{
  Q_OBJECT

public:
  explicit pqMRNavStudyToolbar(QWidget* parent = nullptr);

private Q_SLOTS:
  /// Active image -> Vessel Segmentation -> Centerline Extraction -> Centerline PCHIP ->
  /// Virtual Fixture Tube, and the MRbot Navigation Simulator under the Normal flow.
  void buildStudy();
  /// The button is enabled while the active source produces an image.
  void updateEnabled();

private:
  QAction* Study;
};

#endif
