// SPDX-License-Identifier: GPL-3.0-or-later
// The bus monitor: the frames on the hand's link named and filtered, Pause, a capture to a file, and
// the packet builder's requests sent through the soft limits like every other.
#include "control/busmonitorpanel.h"
#include "control/controlworkspace.h"

#include "dextra/bus/busmonitor.h"
#include "clickon.h"
#include "connecttosim.h"
#include "waitfor.h"

#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdint>

using namespace dextra;

TEST(ControlWorkspace, TheBusMonitorShowsFilteredFramesCapturesAndSendsThroughTheGuard)
{
    QTemporaryDir dir;
    const QString capture = dir.filePath(QStringLiteral("bus.capture"));
    ControlWorkspace w;
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }, 5000)); // the logger polls
    BusMonitorPanel *panel = w.busMonitorPanel();
    ASSERT_TRUE(panel);
    w.findChild<QTabWidget *>()->setCurrentWidget(panel);
    panel->setCapturePathProvider([capture] { return capture; });
    auto *view = panel->findChild<QTableView *>(QStringLiteral("frames"));
    ASSERT_TRUE(view && view->model());
    const QAbstractItemModel *table = view->model();
    const auto cell = [table](int row, int column) { return table->index(row, column).data().toString(); };
    EXPECT_EQ(table->rowCount(), 0);
    click(child(panel, "monitorOn"));
    ASSERT_TRUE(waitFor([&] { return table->rowCount() > 20; }, 5000));
    // The logger's sync reads and the servos' replies, each named with its sender.
    EXPECT_EQ(cell(0, 8), QStringLiteral("logger"));
    bool syncRead = false, reply = false;
    for (int r = 0; r < table->rowCount(); ++r) {
        syncRead = syncRead || cell(r, 3) == QStringLiteral("SYNC_READ");
        reply = reply || (cell(r, 1) == QStringLiteral("←") && cell(r, 6) == QStringLiteral("ok")
                          && !cell(r, 7).isEmpty());
    }
    EXPECT_TRUE(syncRead && reply);

    // Pause freezes the view.
    click(child(panel, "pause"));
    const int frozen = table->rowCount();
    // Hundreds of frames on the bus meanwhile (the logger's, ~1000 a second), across several of
    // the panel's refreshes (every 100 ms): none of them shows.
    const std::uint64_t seen = panel->monitor()->seen();
    ASSERT_TRUE(waitFor([&] { return panel->monitor()->seen() > seen + 500; }, 10000));
    EXPECT_EQ(table->rowCount(), frozen);
    click(child(panel, "pause"));

    // The ID filter: only servo 2's replies from now on (the sync reads go to 0xFE).
    auto *id = child<QSpinBox>(panel, "filterId");
    id->setValue(2);
    const int before = table->rowCount();
    ASSERT_TRUE(waitFor([&] { return table->rowCount() > before + 5; }, 5000));
    for (int r = before; r < table->rowCount(); ++r)
        EXPECT_EQ(cell(r, 2), QStringLiteral("2"));
    id->setValue(-1);

    // Capture, then the packet builder: a PING goes out and is named; a goal past the soft
    // limits is refused by the bus and never shows as a frame.
    click(child(panel, "capture"));
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    auto *instruction = child<QComboBox>(panel, "builderInstruction");
    instruction->setCurrentIndex(instruction->findText(QStringLiteral("PING")));
    const auto pingShown = [&](const QString &servo) {
        for (int r = 0; r < table->rowCount(); ++r)
            if (cell(r, 3) == QStringLiteral("PING") && cell(r, 8) == QStringLiteral("packet builder") && cell(r, 2) == servo)
                return true;
        return false;
    };
    click(child(panel, "builderSend"));
    ASSERT_TRUE(waitFor([&] { return pingShown(QStringLiteral("1")); }, 5000));
    instruction->setCurrentIndex(instruction->findText(QStringLiteral("WRITE")));
    child<QSpinBox>(panel, "builderAddress")->setValue(sts::RegGoalPosition);
    child<QLineEdit>(panel, "builderData")->setText(QStringLiteral("88 13")); // 5000: past the encoder range, motor 1's limits
    click(child(panel, "builderSend"));
    ASSERT_TRUE(waitFor([&] {
        for (const QList<QVariant> &m : messages)
            if (m.at(0).toString().contains(QStringLiteral("soft limits")))
                return true;
        return false;
    }, 5000));
    // Then a PING to servo 2: the builder's requests go on the bus in order, so once it shows,
    // the goal would have shown before it, had it been sent.
    instruction->setCurrentIndex(instruction->findText(QStringLiteral("PING")));
    child<QSpinBox>(panel, "builderId")->setValue(2);
    click(child(panel, "builderSend"));
    ASSERT_TRUE(waitFor([&] { return pingShown(QStringLiteral("2")); }, 5000));
    for (int r = 0; r < table->rowCount(); ++r)
        EXPECT_FALSE(cell(r, 5).contains(QStringLiteral("2A 88 13"))) << r;
    click(child(panel, "capture")); // stop
    QFile f(capture);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    EXPECT_TRUE(text.startsWith(kCaptureHeader));
    EXPECT_TRUE(text.contains(" packet_builder FF FF 01 02 01 FB")) << text.left(400).toStdString();
    EXPECT_FALSE(text.contains("2A 88 13"));
}
