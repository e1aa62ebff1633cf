// SPDX-License-Identifier: GPL-3.0-or-later
// Design files: save and open round trip, a malformed file refused with the core's message, the
// question before losing changes, a dropped file, the recent files and the document's name.
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "common/settings.h"
#include "designworkspacefixture.h"

#include "dextra/design/designfile.h"

#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QMimeData>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QUrl>

#include <gtest/gtest.h>

using namespace dextra;

TEST_F(DesignWorkspaceTest, SaveAndOpenRoundTrip)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("hand.json"));
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::LeverTip),
         canvas->handleViewPos(DesignCanvas::Handle::LeverTip) + QPoint(-9, -4));
    const DesignState edited = model->state();
    savePath = path;

    ASSERT_TRUE(window->design()->save()); // no file yet: Save asks for a path (injected)
    EXPECT_FALSE(window->isWindowModified());
    EXPECT_TRUE(window->windowTitle().startsWith(QStringLiteral("hand.json")));

    window->design()->newDocument();
    ASSERT_NE(model->state(), edited);
    ASSERT_TRUE(window->design()->openFile(path));
    EXPECT_EQ(model->state().document.design, edited.document.design);
    EXPECT_EQ(model->state().document.thetaA0, edited.document.thetaA0) << "the chosen start angle is kept in the file";
    EXPECT_EQ(model->filePath(), path);
    EXPECT_TRUE(messages.isEmpty());
}

TEST_F(DesignWorkspaceTest, MalformedFileShowsTheCoreMessageAndLeavesTheDesignUntouched)
{
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre),
         canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre) + QPoint(10, 0));
    const DesignState before = model->state();
    const int steps = model->undoStack()->count();
    QTemporaryDir dir;
    for (const QByteArray &bytes : {QByteArray("{ this is not json"),
                                    QByteArray(R"({"format":"dextra-design","version":1,"R_A":-0.1})")}) {
        const QString path = dir.filePath(QStringLiteral("bad.json"));
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(bytes);
        f.close();
        messages.clear();

        EXPECT_FALSE(window->design()->openFile(path));

        ASSERT_EQ(messages.size(), 1);
        const QString coreMessage = loadDesignDocument(path).errorString();
        ASSERT_FALSE(coreMessage.isEmpty());
        EXPECT_TRUE(messages.front().contains(coreMessage)) << messages.front().toStdString();
        EXPECT_EQ(model->state(), before);
        EXPECT_EQ(model->undoStack()->count(), steps);
        EXPECT_TRUE(window->isWindowModified());
    }
}

TEST_F(DesignWorkspaceTest, ClosingAsksBeforeLosingChanges)
{
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::PulleyRim),
         canvas->handleViewPos(DesignCanvas::Handle::PulleyRim) + QPoint(-5, -5));
    saveAnswer = QMessageBox::Cancel;
    EXPECT_FALSE(window->close());
    EXPECT_TRUE(window->isVisible());
    saveAnswer = QMessageBox::Discard;
    EXPECT_TRUE(window->close());
}

TEST_F(DesignWorkspaceTest, DroppingAFileOpensIt)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("dropped.json"));
    DesignDocument doc = model->state().document;
    doc.design.geometry.rA = 0.0586;
    ASSERT_TRUE(saveDesignDocument(doc, path).ok());
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    const QPoint at = window->rect().center();
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window.get(), &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window.get(), &drop);
    EXPECT_DOUBLE_EQ(model->design().geometry.rA, 0.0586);
    EXPECT_EQ(model->filePath(), path);
}

TEST_F(DesignWorkspaceTest, SavedFilesAreRecentAndTheLayoutIsRemembered)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("recent.json"));
    ASSERT_TRUE(window->design()->saveTo(path));
    EXPECT_EQ(settings::value(settings::kRecentFiles).toStringList().value(0), QFileInfo(path).absoluteFilePath());
    EXPECT_EQ(settings::value(settings::kLastFolder).toString(), QFileInfo(path).absolutePath());

    auto *plotsDock = window->findChild<QDockWidget *>(QStringLiteral("plotsDock"));
    ASSERT_NE(plotsDock, nullptr);
    plotsDock->hide();
    window->design()->setAngleUnit(AngleUnit::Radians);
    ASSERT_TRUE(window->close());

    MainWindow second;
    second.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&second));
    EXPECT_TRUE(second.findChild<QDockWidget *>(QStringLiteral("plotsDock"))->isHidden());
    EXPECT_EQ(second.design()->angleUnit(), AngleUnit::Radians);
    // Restore the defaults for the other tests.
    second.findChild<QDockWidget *>(QStringLiteral("plotsDock"))->show();
    second.design()->setAngleUnit(AngleUnit::Degrees);
    second.close();
}

TEST_F(DesignWorkspaceTest, TheBuiltInDesignIsCalledByItsName)
{
    EXPECT_EQ(window->design()->documentName(), DesignWorkspace::tr("Table III (built-in)"));
    EXPECT_TRUE(window->windowTitle().contains(DesignWorkspace::tr("Table III (built-in)")));
}
