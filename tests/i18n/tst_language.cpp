// SPDX-License-Identifier: GPL-3.0-or-later
// The translations as a user meets them: a main window built under each language, compared
// with the English one text by text.
#include "language.h"
#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QMenuBar>
#include <QRegularExpression>
#include <QTabWidget>
#include <QTranslator>

#include <gtest/gtest.h>

using namespace dextra;

namespace {

/// Every user-visible label of the window's chrome, in a stable order.
QStringList visibleTexts(MainWindow &w)
{
    QStringList texts{w.windowTitle()};
    std::function<void(QMenu *)> walk = [&](QMenu *menu) {
        texts << menu->title();
        for (QAction *a : menu->actions()) {
            if (a->isSeparator())
                continue;
            if (a->menu())
                walk(a->menu());
            else
                texts << a->text() << a->toolTip() << a->statusTip();
        }
    };
    for (QAction *a : w.menuBar()->actions())
        if (a->menu())
            walk(a->menu());
    for (QDockWidget *dock : w.findChildren<QDockWidget *>())
        texts << dock->windowTitle();
    for (int i = 0; i < w.workspaces()->count(); ++i)
        texts << w.workspaces()->tabText(i);
    return texts;
}

/// Texts that are symbols, numbers, file names or proper names need no translation.
bool needsTranslation(const QString &text)
{
    static const QRegularExpression words(QStringLiteral("[A-Za-z]{3,}"));
    static const QStringList proper{QStringLiteral("Dextra Studio"), QStringLiteral("English"),
                                    QStringLiteral("Deutsch"), QStringLiteral("CSV"), QStringLiteral("JSON"),
                                    QStringLiteral("PNG"), QStringLiteral("SVG")};
    QString stripped = text;
    stripped.remove(QLatin1Char('&'));
    for (const QString &p : proper)
        stripped.remove(p);
    if (QFileInfo(stripped).suffix() == QLatin1String("json"))
        return false; // a recent file's name
    return stripped.contains(words);
}

class LanguageTest : public ::testing::TestWithParam<const char *>
{};

} // namespace

TEST_P(LanguageTest, EveryMenuActionDockAndTabIsTranslated)
{
    QStringList english;
    {
        MainWindow w;
        english = visibleTexts(w);
    }
    const QLocale locale{QLatin1String(GetParam())};
    ASSERT_FALSE(installTranslators(*qApp, locale, QStringLiteral(DEXTRA_QM_DIR)).isEmpty())
        << "no .qm for " << GetParam() << " in " << DEXTRA_QM_DIR;
    QStringList translated;
    {
        MainWindow w;
        translated = visibleTexts(w);
    }
    // Take the translators out again so the next case starts from English.
    for (QTranslator *t : qApp->findChildren<QTranslator *>()) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }
    QLocale::setDefault(QLocale(QLocale::English));
    ASSERT_EQ(english.size(), translated.size());
    int checked = 0;
    for (qsizetype i = 0; i < english.size(); ++i) {
        if (!needsTranslation(english[i]))
            continue;
        ++checked;
        EXPECT_NE(english[i], translated[i]) << GetParam() << ": untranslated \"" << english[i].toStdString() << '"';
    }
    EXPECT_GT(checked, 30); // the window really has that many labels
}

TEST_P(LanguageTest, NumbersFollowTheLocale)
{
    const QLocale locale{QLatin1String(GetParam())};
    installTranslators(*qApp, locale, QStringLiteral(DEXTRA_QM_DIR));
    EXPECT_EQ(QLocale().toString(1.5, 'f', 1), locale.toString(1.5, 'f', 1));
    if (locale.language() == QLocale::German) {
        EXPECT_EQ(QLocale().toString(1.5, 'f', 1), QStringLiteral("1,5"));
    }
    for (QTranslator *t : qApp->findChildren<QTranslator *>()) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }
    QLocale::setDefault(QLocale(QLocale::English));
}

INSTANTIATE_TEST_SUITE_P(Languages, LanguageTest, ::testing::Values("de", "zh_CN"));

TEST(Language, SavedChoiceOverridesTheSystemLocale)
{
    EXPECT_EQ(uiLocale(QString()), QLocale::system());
    EXPECT_EQ(uiLocale(QStringLiteral("de")).language(), QLocale::German);
    EXPECT_EQ(uiLocale(QStringLiteral("zh_CN")).territory(), QLocale::China);
    EXPECT_EQ(availableLanguages().size(), 4);
    EXPECT_TRUE(availableLanguages().front().code.isEmpty());
}
