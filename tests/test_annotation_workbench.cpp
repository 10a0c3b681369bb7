// The annotation workbench driven as an operator drives it, offscreen: its actions, keys and
// mouse for the brush, undo and save; the files it saves equal the command line's.
#include "tests/AnnotationClouds.h"

#include "core/affordance/AnnotationSession.h"
#include "core/affordance/BoxGeometry.h"
#include "core/affordance/DatasetFolder.h"
#include "core/affordance/PartDataset.h"
#include "core/affordance/PartLibrary.h"
#include "core/affordance/PartSetEvaluation.h"
#include "core/affordance/PointNetAffordance.h"
#include "widgets/annotate/AnnotationDocument.h"
#include "widgets/annotate/AnnotationView.h"
#include "widgets/annotate/AnnotationWorkbench.h"
#include "widgets/annotate/BoxFields.h"
#include "widgets/annotate/RetrainCompare.h"
#include "widgets/dialogs/AffordanceComparisonDialog.h"
#include "widgets/dialogs/AffordanceTrainingDialog.h"
#include "widgets/session/AffordanceTrainingJob.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/views/VtkView.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QApplication>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include <set>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

constexpr int kTrainMs = 300000; // a training step and the scoring take seconds on a loaded 2-core machine

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The cloud as a file, so that the workbench and the command line read the same one.
QString writeCloud(const QTemporaryDir& dir, std::size_t n) {
  LabelledPart p;
  p.cloud = test::boxSurfaceCloud(n);
  p.labels.assign(n, 0);
  appendPart(dir.filePath("src").toStdString(), p);
  return dir.filePath("src/0000.ply");
}

} // namespace

class TestAnnotationWorkbench : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void operatorAnnotatesSavesAndMatchesTheCommandLine() {
    QTemporaryDir dir;
    const QString cloud = writeCloud(dir, 3000);
    AnnotationWorkbench w;
    w.resize(1200, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // 1: open the cloud (the file dialog's answer); the fitted box and its +z face are there.
    QVERIFY(w.document()->openCloudFile(cloud));
    QVERIFY(w.countsText().startsWith("positives "));
    const QString onTop = w.countsText();
    // 2: the surface is the box's +x face (key 2).
    QTest::keyClick(&w, Qt::Key_2);
    QCOMPARE(w.document()->session().face(), 1);
    QVERIFY(w.countsText() != onTop);
    // 3, 4: category and kind; 5: save.
    w.setDatasetFolder(dir.filePath("gui"));
    w.categoryEdit()->setText("Door");
    w.kindEdit()->setText("handle");
    w.action("save")->trigger();
    QVERIFY2(w.messageText().startsWith("Saved"), qPrintable(w.messageText()));
    QCOMPARE(w.datasetTree()->topLevelItemCount(), 1);

    QProcess p;
    p.start(qEnvironmentVariable("ADARPG_BIN"),
            {"affordance", "annotate", "--cloud", cloud, "--face", "+x", "--category", "Door", "--kind", "handle",
             "--out", dir.filePath("cli")});
    QVERIFY(p.waitForFinished(120000));
    QCOMPARE(p.exitCode(), 0);
    for (const char* f : {"0000.json", "0000.ply", "index.json"})
      QCOMPARE(bytes(dir.filePath(QString("gui/") + f)), bytes(dir.filePath(QString("cli/") + f)));
  }

  void brushByMouseAndUndoByKey() {
    QTemporaryDir dir;
    AnnotationWorkbench w;
    w.resize(1200, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.document()->openCloudFile(writeCloud(dir, 3000)));
    const std::size_t before = w.document()->session().positives();
    QWidget* view = w.view()->vtkView();
    // The part is framed in the middle of the view: a brush stroke there adds points.
    QTest::keyClick(&w, Qt::Key_B);
    QVERIFY(w.action("brushOn")->isChecked());
    w.brushRadius()->setValue(40);
    QTest::mousePress(view, Qt::LeftButton, {}, view->rect().center());
    QTest::mouseRelease(view, Qt::LeftButton, {}, view->rect().center());
    const std::size_t added = w.document()->session().positives();
    QVERIFY(added > before);
    QCOMPARE(w.countsText(), QString("positives %1, negatives %2").arg(added).arg(3000 - added));
    // Remove mode takes points off again.
    QTest::keyClick(&w, Qt::Key_E);
    QTest::mousePress(view, Qt::LeftButton, {}, view->rect().center());
    QVERIFY(w.document()->session().positives() < added);
    // Undo twice gives back the first labels; redo once the added ones.
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w.document()->session().positives(), added);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w.document()->session().positives(), before);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(w.document()->session().positives(), added);
  }

  void clickingAFaceChoosesItAndABoxDragIsOneStep() {
    QTemporaryDir dir;
    AnnotationWorkbench w;
    w.resize(1200, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    AnnotationDocument* doc = w.document();
    QVERIFY(doc->openCloudFile(writeCloud(dir, 3000)));
    QWidget* view = w.view()->vtkView();
    QCOMPARE(doc->session().face(), 5);
    // A click beside the box turns nothing into a step.
    QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(5, 5));
    QCOMPARE(doc->undoStack()->count(), 0);
    // A click on a side face turned toward the camera makes it the surface: one step.
    const PartBox box = doc->session().part().box;
    int face = -1;
    for (int f = 0; f < 4 && face < 0; ++f)
      if ((f % 2 ? 1.0f : -1.0f) * box.pose.linear().col(f / 2).dot(w.view()->camera().back()) > 0.3f) face = f;
    QVERIFY(face >= 0);
    const std::size_t onTop = doc->session().positives();
    QTest::mouseClick(view, Qt::LeftButton, {}, w.view()->handlePosition(face).toPoint());
    QCOMPARE(doc->session().face(), face);
    QCOMPARE(doc->undoStack()->count(), 1);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc->session().face(), 5);
    QCOMPARE(doc->session().positives(), onTop);

    // A drag relabels at every step and is one undo step when it ends, back to where it began.
    PartBox wider = box, widest = box;
    wider.local.max().x() += 0.01f;
    widest.local.max().x() += 0.02f;
    doc->previewBox(wider);
    doc->previewBox(widest);
    QVERIFY(doc->previewing());
    QVERIFY(sameBox(doc->session().part().box, widest));
    QCOMPARE(doc->undoStack()->count(), 1); // the face step, undone, is still there to redo
    doc->setBox(widest);
    QVERIFY(!doc->previewing());
    QCOMPARE(doc->undoStack()->index(), 1);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(sameBox(doc->session().part().box, box, 0.0f));
    QCOMPARE(doc->session().positives(), onTop);
    // A preview that another edit interrupts is dropped: the box goes back.
    doc->previewBox(wider);
    doc->chooseFace(4);
    QVERIFY(sameBox(doc->session().part().box, box, 0.0f));
    QCOMPARE(doc->session().face(), 4);
    // A drop where the drag began is no step.
    const int steps = doc->undoStack()->count();
    doc->previewBox(wider);
    doc->setBox(box);
    QCOMPARE(doc->undoStack()->count(), steps);

    // A typed side: one step; the other values stay as they were.
    QDoubleSpinBox* sideX = w.boxFields()->field(1, 0);
    const float wasX = box.local.sizes().x();
    sideX->setValue(sideX->value() + 5.0);
    QCOMPARE(doc->undoStack()->count(), steps + 1);
    QVERIFY(std::abs(doc->session().part().box.local.sizes().x() - (wasX + 0.005f)) < 1e-4f);
    QVERIFY(std::abs(doc->session().part().box.local.sizes().y() - box.local.sizes().y()) < 1e-6f);
  }

  void retrainingTakesTheSavedPartAndComparesOnHeldOutParts() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QTemporaryDir dir;
    // A part set of three library parts, and two others held out.
    PartLibraryOptions o;
    o.viewsPerPart = 0;
    o.fullPerPart = 1;
    std::vector<LabelledPart> library = generatePartLibrary(o);
    const QString train = dir.filePath("train"), heldOut = dir.filePath("heldout");
    saveDataset(train.toStdString(), {library[0], library[1], library[2]}, "test");
    saveDataset(heldOut.toStdString(), {library[40], library[90]}, "test");
    QSettings().setValue(settings::kComparisonHeldOutDir, heldOut);

    AnnotationWorkbench w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.document()->openCloudFile(writeCloud(dir, 3000)));
    w.setDatasetFolder(train);
    w.categoryEdit()->setText("Drawer");
    w.action("save")->trigger();
    QCOMPARE(w.datasetTree()->topLevelItemCount(), 4);

    w.action("retrain")->trigger();
    AffordanceTrainingDialog* training = w.retraining()->trainingDialog();
    QVERIFY(training && training->isVisible());
    TrainingRequest r = training->request();
    QCOMPARE(r.dataDir, train);
    QVERIFY(r.weightsFile.startsWith(train + "_part_affordance_"));
    r.epochs = 1; // one step of four clouds: the data, not the model, is what is checked
    r.batch = 4;
    r.points = 1024;
    training->setRequest(r);
    QSignalSpy ready(training->job(), &AffordanceTrainingJob::dataReady);
    training->startTraining();
    QVERIFY(QTest::qWaitFor([&] { return !training->job()->running(); }, kTrainMs));
    QCOMPARE(ready.count(), 1);
    QCOMPARE(ready.first().at(0).toInt(), 4); // the three parts and the one saved here
    QVERIFY2(QFile::exists(r.weightsFile), qPrintable(training->statusText()));

    // The comparison opens on the held-out parts by itself, off the GUI thread.
    AffordanceComparisonDialog* comparison = w.retraining()->comparisonDialog();
    QVERIFY(comparison && comparison->isVisible());
    QVERIFY(QTest::qWaitFor([&] { return comparison->table()->rowCount() > 0; }, kTrainMs));
    QTableWidget* table = comparison->table();
    const std::vector<LabelledPart> held = loadDataset(heldOut.toStdString());
    std::set<std::string> categories;
    for (const auto& p : held) categories.insert(p.category);
    QCOMPARE(table->rowCount(), int(categories.size()) + 1);
    QCOMPARE(table->item(table->rowCount() - 1, 0)->text(), QString("all"));
    QCOMPARE(table->item(table->rowCount() - 1, 1)->text(), QString("2"));
    // "F1 in use" is the embedded weights' F1 on those parts, as the command line computes it.
    PointNetAffordance embedded;
    const double inUse = evaluatePartSet(held, embedded).all.f1();
    QCOMPARE(table->item(table->rowCount() - 1, 2)->text(), QString::number(inUse, 'f', 3));

    QSignalSpy chosen(&w, &AnnotationWorkbench::affordanceWeightsChosen);
    QVERIFY(comparison->useButton()->isEnabled());
    comparison->useButton()->click();
    QCOMPARE(chosen.count(), 1);
    QCOMPARE(chosen.first().at(0).toString(), r.weightsFile);
    QCOMPARE(QSettings().value(settings::kAffordanceWeights).toString(), r.weightsFile);
    QVERIFY(!comparison->useButton()->isEnabled()); // they are the weights in use now
    QFile::remove(r.weightsFile);
    QFile::remove(QFileInfo(r.weightsFile).absolutePath() + "/" + QFileInfo(r.weightsFile).completeBaseName() +
                  "_loss.csv");
  }

  void badInputSaysWhatAndKeepsWorking() {
    QTemporaryDir dir;
    AnnotationWorkbench w;
    w.show();
    QVERIFY(!w.document()->openCloudFile(dir.filePath("missing.ply")));
    QVERIFY(w.messageText().contains("missing.ply"));
    QVERIFY(!w.document()->isOpen());
    QVERIFY(!w.document()->openCloudFile(writeCloud(dir, 300)));
    QVERIFY(w.messageText().contains("fewer than the model's first sampling level"));
    QVERIFY(w.document()->openCloudFile(dir.filePath("src/0000.ply")) == false); // still 300 points
    QTemporaryDir ok;
    QVERIFY(w.document()->openCloudFile(writeCloud(ok, 2000)));
    // No category: nothing is written, the panel says why.
    w.setDatasetFolder(dir.filePath("out"));
    w.action("save")->trigger();
    QVERIFY(w.messageText().contains("category"));
    QVERIFY(!QFile::exists(dir.filePath("out/index.json")));
    // A corrupt entry in the browsed set is named with its file.
    w.categoryEdit()->setText("Door");
    w.action("save")->trigger();
    QFile::remove(dir.filePath("out/0000.ply"));
    w.setDatasetFolder(dir.filePath("out"));
    QVERIFY(w.messageText().contains("0000.ply"));
  }
};

int main(int argc, char** argv) {
  VtkView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  TestAnnotationWorkbench t;
  return QTest::qExec(&t, argc, argv);
}
#include "test_annotation_workbench.moc"
