// SPDX-License-Identifier: GPL-3.0-or-later
// The CSV and file helpers every format shares.
#include "dextra/formats/csv.h"
#include "dextra/formats/file.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

TEST(Csv, NumbersInTheCLocaleAndNoValueIsAnEmptyField)
{
    EXPECT_EQ(csv::fixed(1.23456, 3), "1.235");
    EXPECT_EQ(csv::fixed(std::nan(""), 3), "");
    EXPECT_EQ(csv::general(0.1 + 0.2, 12), "0.3");
    EXPECT_EQ(csv::general(INFINITY), "");
    EXPECT_TRUE(std::isnan(*csv::numberOrEmpty(QString())));
    EXPECT_FALSE(csv::numberOrEmpty(QStringLiteral("inf")));
    EXPECT_FALSE(csv::numberOrEmpty(QStringLiteral("1,5")));
    EXPECT_EQ(*csv::numberOrEmpty(QStringLiteral("-2.5e-3")), -2.5e-3);
}

TEST(Csv, QuotedFieldsRoundTripWithCommasAndQuotes)
{
    const QString text = QStringLiteral("a, \"b\" c");
    const QString line = QStringLiteral("1,") + QString::fromUtf8(csv::quoted(text)) + QStringLiteral(",");
    EXPECT_EQ(csv::fields(line), (QStringList{QStringLiteral("1"), text, QString()}));
}

TEST(Csv, ATableIsRefusedWithTheMissingColumnOrTheLineOfAShortRow)
{
    const QStringList lines{QStringLiteral("# comment"), QStringLiteral("a,b"), QStringLiteral("1,2"), QStringLiteral("3"),
                            QString(), QStringLiteral("x")};
    int at = 0;
    Result<csv::Table> missing = csv::readTable(lines, at, {QStringLiteral("c")}, QStringLiteral("t.csv"));
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.errorString(), QStringLiteral("t.csv: line 2: missing column 'c'"));
    at = 0;
    Result<csv::Table> shortRow = csv::readTable(lines, at, {QStringLiteral("a")}, QStringLiteral("t.csv"));
    ASSERT_FALSE(shortRow);
    EXPECT_EQ(shortRow.errorString(), QStringLiteral("t.csv: line 4: expected 2 fields, got 1"));
    const QStringList good{QStringLiteral("a,b"), QStringLiteral("1,2"), QString(), QStringLiteral("x,y")};
    at = 0;
    Result<csv::Table> first = csv::readTable(good, at, {QStringLiteral("b")}, QStringLiteral("t.csv"));
    ASSERT_TRUE(first) << first.errorString().toStdString();
    EXPECT_EQ(first->rows.size(), 1);
    EXPECT_EQ(first->lines.front(), 2);
    EXPECT_EQ(at, 2); // stopped at the empty line: the next table starts after it
}

TEST(Csv, TextLinesDropLineEndsAndRefuseBinaryData)
{
    Result<QStringList> lines = csv::textLines("a\r\nb\n\n\n", QStringLiteral("t.csv"));
    ASSERT_TRUE(lines);
    EXPECT_EQ(*lines, (QStringList{QStringLiteral("a"), QStringLiteral("b")}));
    EXPECT_FALSE(csv::textLines(QByteArrayView("a\0b", 3), QStringLiteral("t.csv")));
}

TEST(File, AFailedWriteLeavesTheOldFileAndABoundedReadRefusesMore)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("f.json"));
    ASSERT_TRUE(writeFileAtomically(path, "old"));
    // A directory where the file should go: the write fails, naming the path.
    const Status s = writeFileAtomically(dir.filePath(QStringLiteral("missing/f.json")), "new");
    ASSERT_FALSE(s);
    EXPECT_TRUE(s.errorString().contains(QStringLiteral("missing/f.json"))) << s.errorString().toStdString();
    EXPECT_EQ(*readFileLimited(path, 10, QStringLiteral("a test file")), "old");
    Result<QByteArray> tooBig = readFileLimited(path, 2, QStringLiteral("a test file"));
    ASSERT_FALSE(tooBig);
    EXPECT_TRUE(tooBig.errorString().startsWith(path)) << tooBig.errorString().toStdString();
}
