// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-studio: opens on the built hand's design (Table III), or on the file given.
#include "handworkspaces.h"
#include "language.h"
#include "mainwindow.h"
#include "settings.h"

#include <QApplication>
#include <QCommandLineParser>

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Dextra Studio"));
    QApplication::setOrganizationName(QStringLiteral("Dextra"));
    QApplication::setApplicationVersion(QStringLiteral(DEXTRA_VERSION));
    // Before any window exists: View ▸ Language takes effect at the next start.
    dextra::installTranslators(app, dextra::uiLocale(dextra::settings::value(dextra::settings::kLanguage).toString()));

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "Design and control the Dextra hand"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), QApplication::translate("main", "Design file to open"),
                                 QStringLiteral("[file]"));
    parser.process(app);

    dextra::MainWindow window;
    window.newDocument(); // the built hand (Table III, resource :/designs/table3.json)
    dextra::installHandWorkspaces(window); // Control (issue #4) and Play (issue #6) tabs
    window.show();
    if (!parser.positionalArguments().isEmpty())
        window.openFile(parser.positionalArguments().constFirst()); // on error: a message, Table III stays
    return app.exec();
}
