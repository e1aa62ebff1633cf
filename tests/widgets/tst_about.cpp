// SPDX-License-Identifier: GPL-3.0-or-later
#include "aboutdialog.h"

#include <QApplication>

#include <gtest/gtest.h>

using namespace dextra;

TEST(AboutDialog, NamesTheVersionAndEveryRuntimeLicence)
{
    QApplication::setApplicationVersion(QStringLiteral(DEXTRA_VERSION));
    const AboutDialog about;
    const QString html = about.html();
    EXPECT_TRUE(html.contains(QStringLiteral("Dextra Studio " DEXTRA_VERSION)));
    EXPECT_TRUE(html.contains(QStringLiteral("General Public License")));
    for (const char *library : {"Qt", "Eigen", "NLopt"})
        EXPECT_TRUE(html.contains(QLatin1String(library))) << library;
    for (const char *licence : {"LGPL 3.0", "Mozilla Public License 2.0", "LGPL 2.1"})
        EXPECT_TRUE(html.contains(QLatin1String(licence))) << licence;
    EXPECT_TRUE(html.contains(QString::fromLatin1(qVersion())));
    EXPECT_TRUE(html.contains(QStringLiteral("3.4."))); // Eigen 3.4 from Debian 12
}
