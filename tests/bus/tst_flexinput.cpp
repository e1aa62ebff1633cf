// SPDX-License-Identifier: GPL-3.0-or-later
// Flex-sensor text lines: parsing, clock mapping, and the logger merging dextra-sim's flex
// pty with the bus pty.
#include "dextra/bus/datalogger.h"
#include "dextra/bus/flexinput.h"
#include "simprocess.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace dextra;

TEST(FlexInput, ParsesArduinoAndSimulatorLines)
{
    FlexLineFormat arduino;
    arduino.valueScale = 5000.0 / 1023;
    auto a = parseFlexLine("123456,512\r\n", arduino);
    ASSERT_TRUE(a);
    EXPECT_TRUE(a->hasTime);
    EXPECT_DOUBLE_EQ(a->deviceTime, 0.123456);
    EXPECT_NEAR(a->mv[0], 2502.4, 0.1);
    FlexLineFormat two;
    two.valueColumns[1] = 2;
    auto b = parseFlexLine("10 1200.5\t1300", two);
    ASSERT_TRUE(b);
    EXPECT_DOUBLE_EQ(b->mv[1], 1300);
    EXPECT_FALSE(parseFlexLine("hello,world", arduino));
    EXPECT_FALSE(parseFlexLine("12", arduino));
    EXPECT_FALSE(parseFlexLine("12,nan", arduino));
    EXPECT_FALSE(parseFlexLine("12,1e308", arduino)); // finite, but not once scaled to mV (found by fuzz_flex_line)
    FlexLineFormat noTime;
    noTime.timeColumn = -1;
    noTime.valueColumns[0] = 0;
    auto c = parseFlexLine("777", noTime);
    ASSERT_TRUE(c);
    EXPECT_FALSE(c->hasTime);
}

TEST(FlexInput, LoggerMergesTheFlexPtyWithTheBus)
{
    SimProcess sim({QStringLiteral("--flex")});
    ASSERT_FALSE(sim.path().isEmpty());
    while (!sim.process().canReadLine() && sim.process().waitForReadyRead(2000)) {
    }
    const QString flexPath = QString::fromLocal8Bit(sim.process().readLine()).trimmed();
    ASSERT_TRUE(flexPath.startsWith(QStringLiteral("/dev/pts/"))) << flexPath.toStdString();

    SerialTransport bus(PortSettings{sim.path(), 1000000});
    ASSERT_TRUE(bus.open());
    BusOptions o;
    o.timeout = 0.05;
    BusController controller(bus, o);
    FlexLineFormat format;
    format.valueColumns[1] = 2;
    FlexSerialInput flex(std::make_unique<SerialTransport>(PortSettings{flexPath, 115200}), format);
    ASSERT_TRUE(flex.open());

    QTemporaryDir dir;
    LogOptions lo;
    lo.rate = 200;
    lo.duration = 30; // a bound only: the run ends once enough rows carry flex (slow under ASan)
    DataLogger logger(controller, lo);
    flex.setClock(&bus);
    logger.setFlexSource(&flex);
    ASSERT_TRUE(logger.openCsv(dir.filePath(QStringLiteral("flex.csv"))));
    int withFlex = 0;
    double worstLag = 0;
    logger.run([&](const LogRow &row) {
        if (row.hasFlex) {
            ++withFlex;
            EXPECT_NEAR(row.flexMv[0], 1200, 20); // extended finger
            worstLag = std::max(worstLag, row.time - row.flexTime);
        }
        return withFlex <= 100 || flex.lines() <= 200u;
    });
    EXPECT_GT(withFlex, 50);
    EXPECT_GT(flex.lines(), 200u);
    EXPECT_LE(flex.badLines(), 1u); // the first line may be cut by the pty open
    EXPECT_LT(worstLag, 0.05);
}
