// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace dextra {

class ControlWorkspace;
class HandConnection;
class MainWindow;
class PlayWorkspace;

struct HandWorkspaces
{
    ControlWorkspace *control = nullptr;
    PlayWorkspace *play = nullptr;
    HandConnection *connection = nullptr; ///< the one link to the hand, owned by the window
};

/**
 * Adds the Control and Play workspaces to the window as tabs, on one HandConnection that the
 * window owns (so switching tabs never touches the link), and keeps them in step with the
 * open design:
 * - Control, its calibration wizard, Play and the live twin all use that connection; the
 *   status bar shows its state and port in every workspace, with a Connect / Disconnect
 *   button (the port chosen in the Control workspace);
 * - the design file's motor calibrations and the shown stroke go to both (extension = θ_A0,
 *   flexion = θ_A0 + Δθ_A plus the firmware's over-flex, in each motor's steps);
 * - the design file itself goes to the Control workspace, for the header of its recordings;
 * - calibrations made in the Control workspace become one undoable edit of the file's `motors`;
 * - the lever angle measured on motor 1 is the live twin on the canvas and the cos φ plot;
 * - exhibition mode hides the window's own chrome; status messages go to the status bar.
 * The window owns the workspaces. GUI thread only.
 */
HandWorkspaces installHandWorkspaces(MainWindow &window);

} // namespace dextra
