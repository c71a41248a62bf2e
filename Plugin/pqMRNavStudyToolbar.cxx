// SPDX-License-Identifier: BSD-3-Clause
#include "pqMRNavStudyToolbar.h"

#include "pqActiveObjects.h"
#include "pqOutputPort.h"
#include "pqPVApplicationCore.h"
#include "pqPythonManager.h"
#include "vtkPVDataInformation.h"
#include "vtkPythonInterpreter.h"

#include <QAction>
#include <QMessageBox>

namespace
{
bool IsImage(pqOutputPort* port)
{
  return port && port->getDataInformation()->GetDataSetType() == VTK_IMAGE_DATA;
}
} // namespace

pqMRNavStudyToolbar::pqMRNavStudyToolbar(QWidget* parent)
  : QToolBar("MRNav", parent)
{
  this->setObjectName("MRNavToolbar");
  this->Study = this->addAction("MRNav Study");
  this->Study->setObjectName("MRNavStudy");
  this->Study->setToolTip(
    "Build the navigation study on the active image: vessel segmentation, centerline, "
    "PCHIP path, corridor and the simulated navigation (Normal flow), with line charts.");
  QObject::connect(this->Study, &QAction::triggered, this, &pqMRNavStudyToolbar::buildStudy);
  QObject::connect(
    &pqActiveObjects::instance(), &pqActiveObjects::portChanged, this, &pqMRNavStudyToolbar::updateEnabled);
  QObject::connect(
    &pqActiveObjects::instance(), &pqActiveObjects::dataUpdated, this, &pqMRNavStudyToolbar::updateEnabled);
  this->updateEnabled();
}

void pqMRNavStudyToolbar::updateEnabled()
{
  this->Study->setEnabled(IsImage(pqActiveObjects::instance().activePort()));
}

void pqMRNavStudyToolbar::buildStudy()
{
  if (!IsImage(pqActiveObjects::instance().activePort()))
  {
    QMessageBox::warning(
      this, "MRNav Study", "Select an image (an angiogram) in the Pipeline Browser first.");
    return;
  }
  // The study is defined once, in the mrnav Python package (mrnav/pipeline.py), which
  // mrnav.study and pvpython scripts build from too: the button runs it in ParaView's Python.
  pqPVApplicationCore* core = pqPVApplicationCore::instance();
  pqPythonManager* python = core ? core->pythonManager() : nullptr;
  // initializeInterpreter() is false when the interpreter already runs (a Python shell or a
  // start-up script opened it).
  if (!python || !(python->interpreterIsInitialized() || python->initializeInterpreter()) ||
    vtkPythonInterpreter::RunSimpleString("import mrnav.pipeline\nmrnav.pipeline.build_gui_study()\n") != 0)
  {
    const char* text = "The study could not be built (View > Output Messages says why). It is built by "
                       "the mrnav Python package: install MRNav's Debian package, or put the checkout's "
                       "pvpython folder on PYTHONPATH.";
    qCritical("MRNav Study: %s", text);
    // Opened, not executed: the dialog does not block (a test playing events ends, and fails).
    auto* box = new QMessageBox(QMessageBox::Warning, "MRNav Study", text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  }
}
