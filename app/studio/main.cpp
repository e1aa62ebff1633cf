// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-studio: opens on the built hand's design (Table III), or on the file given.
#include "control/controlworkspace.h"
#include "shell/handworkspaces.h"
#include "play/playworkspace.h"
#include "common/language.h"
#include "design/designworkspace.h"
#include "shell/mainwindow.h"
#include "shell/recordingstab.h"
#include "recording/recordingsworkspace.h"
#include "common/settings.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QEvent>
#include <QIcon>
#include <QTabWidget>
#include <QTimer>

#include <cstdio>

namespace {

/// Quits the application once `window` has painted its first frame: the check that the studio
/// starts, opens its window and draws it (packaging/dev.sh's run path under test).
class QuitAfterFirstPaint : public QObject
{
public:
    explicit QuitAfterFirstPaint(QObject *parent) : QObject(parent) {}

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (event->type() == QEvent::Paint && !m_armed) {
            m_armed = true;
            // After this paint has been delivered, not from inside it.
            QTimer::singleShot(0, qApp, &QCoreApplication::quit);
        }
        return QObject::eventFilter(watched, event);
    }

private:
    bool m_armed = false;
};

} // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Dextra Studio"));
    QApplication::setOrganizationName(QStringLiteral("Dextra"));
    QApplication::setApplicationVersion(QStringLiteral(DEXTRA_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("org.dextra.Studio"));
    QApplication::setWindowIcon(QIcon::fromTheme(QStringLiteral("org.dextra.Studio"),
                                                 QIcon(QStringLiteral(":/icons/org.dextra.Studio.svg"))));
    // Before any window exists: View ▸ Language takes effect at the next start.
    dextra::installTranslators(app, dextra::uiLocale(dextra::settings::value(dextra::settings::kLanguage).toString()));

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "Design and control the Dextra hand"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), QApplication::translate("main", "Design file (.json) or recording (.csv) to open"),
                                 QStringLiteral("[file]"));
    const QCommandLineOption workspaceOption(
        QStringLiteral("workspace"), QApplication::translate("main", "Start on this workspace: design, control, play or recordings."),
        QStringLiteral("name"), QStringLiteral("design"));
    const QCommandLineOption connectOption(
        QStringLiteral("connect"),
        QApplication::translate("main", "Connect the Control workspace to this serial port at start (\"sim\": the simulated hand)."),
        QStringLiteral("port"));
    const QCommandLineOption exhibitionOption(
        QStringLiteral("exhibition"), QApplication::translate("main", "Start the Play workspace in exhibition mode (a kiosk)."));
    const QCommandLineOption showOnDesignOption(
        QStringLiteral("show-on-design"),
        QApplication::translate("main", "With a recording: draw its measured lever range on the Design workspace, as the "
                                        "Recordings workspace's \"Show on design\" does, and start there."));
    const QCommandLineOption quitAfterPaintOption(
        QStringLiteral("quit-after-paint"),
        QApplication::translate("main", "Quit as soon as the window has painted its first frame (a start-up check)."));
    parser.addOptions({workspaceOption, connectOption, exhibitionOption, showOnDesignOption, quitAfterPaintOption});
    parser.process(app);
    const QStringList workspaceNames{QStringLiteral("design"), QStringLiteral("control"), QStringLiteral("play"),
                                     QStringLiteral("recordings")};
    const int workspace = workspaceNames.indexOf(parser.value(workspaceOption));
    if (workspace < 0) {
        std::fprintf(stderr, "dextra-studio: --workspace: expected design, control, play or recordings, got '%s'\n",
                     qPrintable(parser.value(workspaceOption)));
        return 2;
    }

    const bool recordingGiven = !parser.positionalArguments().isEmpty()
                                && parser.positionalArguments().constFirst().endsWith(QLatin1String(".csv"), Qt::CaseInsensitive);
    if (parser.isSet(showOnDesignOption) && !recordingGiven) {
        std::fprintf(stderr, "dextra-studio: --show-on-design: expected a recording (.csv) to open, got %s\n",
                     parser.positionalArguments().isEmpty() ? "none"
                                                            : qPrintable(QLatin1Char('\'') + parser.positionalArguments().constFirst() + QLatin1Char('\'')));
        return 2;
    }

    dextra::MainWindow window;
    window.design()->newDocument(); // the built hand (Table III, resource :/designs/table3.json)
    const dextra::HandWorkspaces hand = dextra::installHandWorkspaces(window); // the Control and Play tabs
    dextra::RecordingsWorkspace *recordings = dextra::installRecordingsWorkspace(window);
    if (parser.isSet(quitAfterPaintOption))
        window.installEventFilter(new QuitAfterFirstPaint(&window));
    window.show();
    window.workspaces()->setCurrentIndex(parser.isSet(exhibitionOption) ? 2 : workspace);
    if (!parser.positionalArguments().isEmpty()) {
        const QString file = parser.positionalArguments().constFirst();
        if (recordingGiven) {
            window.workspaces()->setCurrentWidget(recordings);
            if (parser.isSet(showOnDesignOption))
                QObject::connect(recordings, &dextra::RecordingsWorkspace::analysed, &window, [&window, recordings](int index) {
                    recordings->holdAgainstDesign(index);
                    window.workspaces()->setCurrentIndex(0); // the Design workspace
                });
            recordings->open(file);
        } else {
            window.design()->openFile(file); // on error: a message, Table III stays
        }
    }
    if (parser.isSet(exhibitionOption)) {
        // A kiosk: with --connect, Play brings up the window's one link to the hand (the
        // Control workspace shows the same link) and reconnects it after a disconnect.
        if (parser.isSet(connectOption)) {
            const QString port = parser.value(connectOption);
            hand.play->setOutputSelection(port == QLatin1String("sim") ? QStringLiteral("sim") : QStringLiteral("bus"), port);
            hand.play->connectOutput();
        }
        hand.play->setExhibitionMode(true);
    } else if (parser.isSet(connectOption)) {
        hand.control->connectToHand(parser.value(connectOption));
    }
    return app.exec();
}
