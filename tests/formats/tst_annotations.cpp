// SPDX-License-Identifier: GPL-3.0-or-later
// Annotations beside a recording: written atomically, read back as written, refused with the
// field and the reason when damaged.
#include "dextra/formats/annotations.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace dextra;

TEST(Annotations, SavedBesideTheRecordingAndReadBackSortedByTime)
{
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("run.csv"));
    EXPECT_EQ(annotationsPath(log), log + QStringLiteral(".annotations.json"));
    // No file yet: no annotations, no error.
    Result<std::vector<Annotation>> none = loadAnnotations(log);
    ASSERT_TRUE(none) << none.errorString().toStdString();
    EXPECT_TRUE(none->empty());

    const std::vector<Annotation> notes{{1.5, QStringLiteral("palm contact, \"hard\"")}, {0.25, QStringLiteral("flexion 1 · 屈曲")}};
    ASSERT_TRUE(saveAnnotations(log, notes));
    Result<std::vector<Annotation>> back = loadAnnotations(log);
    ASSERT_TRUE(back) << back.errorString().toStdString();
    ASSERT_EQ(back->size(), 2u);
    EXPECT_EQ((*back)[0], notes[1]);
    EXPECT_EQ((*back)[1], notes[0]);
    QFile f(annotationsPath(log));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(f.readAll().contains("\"recording\": \"run.csv\""));
}

TEST(Annotations, DamagedFilesAreRefusedWithTheFieldAndTheReason)
{
    const auto error = [](const QByteArray &bytes) { return parseAnnotations(bytes, QStringLiteral("a.json")).errorString(); };
    const QByteArray head = R"({"format": "dextra-annotations", "version": 1, "annotations": )";
    EXPECT_TRUE(error("{").contains(QStringLiteral("not valid JSON"))) << error("{").toStdString();
    EXPECT_TRUE(error("[]").contains(QStringLiteral("one JSON object")));
    EXPECT_TRUE(error(R"({"format": "dextra-design"})").contains(QStringLiteral("format: expected \"dextra-annotations\"")));
    EXPECT_TRUE(error(R"({"format": "dextra-annotations", "version": 2})").contains(QStringLiteral("version: this build reads version 1, got [2]")))
        << error(R"({"format": "dextra-annotations", "version": 2})").toStdString();
    EXPECT_TRUE(error(head + "{}}").contains(QStringLiteral("annotations: must be an array")));
    EXPECT_TRUE(error(head + R"([{"time_s": "1", "text": "x"}]})").contains(QStringLiteral("annotations[0].time_s: must be a finite number")));
    EXPECT_TRUE(error(head + R"([{"time_s": 1, "text": "x"}, {"time_s": 2, "text": "  "}]})")
                    .contains(QStringLiteral("annotations[1].text: must be a non-empty string")));
    const QByteArray longText = head + R"([{"time_s": 1, "text": ")" + QByteArray(501, 'x') + "\"}]}";
    EXPECT_TRUE(error(longText).contains(QStringLiteral("annotations[0].text: 501 characters, at most 500"))) << error(longText).toStdString();
    EXPECT_TRUE(parseAnnotations(head + "[]}", QStringLiteral("ok.json")));
}
