// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-studio: opens on the built hand's design (Table III), or on the file given.
#include "mainwindow.h"

#include "dextra/core/designfile.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Dextra Studio"));
    QApplication::setOrganizationName(QStringLiteral("Dextra"));
    QApplication::setApplicationVersion(QStringLiteral(DEXTRA_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "Design and control the Dextra hand"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), QApplication::translate("main", "Design file to open"),
                                 QStringLiteral("[file]"));
    parser.process(app);

    dextra::MainWindow window;
    auto doc = dextra::loadDesignDocument(QStringLiteral(":/designs/table3.json"));
    if (!parser.positionalArguments().isEmpty()) {
        auto opened = dextra::loadDesignDocument(parser.positionalArguments().constFirst());
        if (opened.ok())
            doc = opened;
        else
            QMessageBox::warning(&window, QApplication::translate("main", "Cannot open design"), opened.errorString());
    }
    if (doc.ok())
        window.setDocument(doc.value());
    window.show();
    return app.exec();
}
