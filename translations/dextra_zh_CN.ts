<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>dextra</name>
    <message>
        <source>cos φ0: must be in [−1, 1], got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cos φ0 never reaches %1 for θ_A0 in [%2, %3] rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>candidate: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a finite number, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be &gt; 0 m, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be at most %1 m, got %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be within ±%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>theta_min..theta_max: empty start-angle range (%1 &gt; %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>theta_min..theta_max: range wider than one turn (%1 rad)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be in [0, %1], got %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be in [%1, %2], got %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be in [%1, %2] rad, got %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be in (0, 2π] rad, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be ≥ 0 m, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lever tip inside the pulley at θ_A = %1 rad (tip %2 m from the pulley centre, pulley radius R_B = %3 m): move the pulley or change R_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missing (a number is required)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a number, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be finite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be an integer in [%1, %2], got %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missing (a string is required)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a string, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>line %1, column %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not valid JSON at %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the file must hold one JSON object (a dextra-design parameter set)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>format: expected &quot;%1&quot;, got &quot;%2&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>version: %1 is newer than this program reads (%2); update Dextra Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>solver: expected &quot;exact&quot; or &quot;paper&quot;, got &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motors: must be an array, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motors[%1]: must be an object, got %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motors[%1].id: %2 is used twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot open (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 bytes is too large for a design file (limit %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: write failed (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: could not finish writing (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>converged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target cost reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>converged (cost tolerance)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>converged (parameter tolerance)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>evaluation limit reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time limit reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped (NLopt code %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>algorithm: unknown &apos;%1&apos; (one of %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bounds: need finite lower &lt; upper, got [%2, %3]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bounds: lower bound must be &gt; 0 m, got %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>variables: choose at least one of R_A, R_B, H, L to vary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max_evaluations: must be in [1, 1000000], got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>inner_candidates: must be in [2, 100000], got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>constraints: need min cos φ ≤ 1, max stroke &gt; 0 and a finite clearance, got %1, %2, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NLopt failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no design met every constraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>goal %1 for servo %2 refused: emergency stop is active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>broadcast goal %1 outside the encoder range 0…4095; not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>broadcast goal %1 outside servo %2&apos;s soft limits %3…%4; not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>goal %1 for servo %2 outside its soft limits %3…%4 (%5); not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>malformed packet (%1 bytes); not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>write of half the goal-position register for servo %1; not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>torque on for servo %1 refused: emergency stop is active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>write without address; not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sync write without address; not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sync write with ragged records; not sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>servo %1 did not answer within %2 ms (%3 attempts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>id: %1 outside 0…253</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>read of %1 bytes at %2: outside the control table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>servo %1 reported an impossible position %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sync write: every record must hold %1 bytes and the frame ≤ 250</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sync read of %1 servos: 1…30 allowed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 cannot be encoded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>servo %1: %2 written but the EEPROM lock failed: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>servo %1: %2 reads back %3 after writing %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed %1 (0…32767) or acceleration %2 (0…254) out of range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed %1 or acceleration %2 out of range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>torque on refused: servo %1 is at step %2, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>servo %1: short feedback block</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>id %1 is already used by another servo on the bus; refused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>servo now at id %1 did not confirm the EEPROM lock: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>servo %1 kept moving; hold it still for the calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>servo %1 reads %2 after midpoint calibration, expected 2048 ± 3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency stop could not be sent: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency stop sent; servo(s) %1 did not confirm torque off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference angle: must be finite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flexion step %1 and extension step %2 are only %3 steps apart (at least 10 needed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>margin: %1 outside 0…1000 steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the travel %1…%2 (with the %3-step margin) crosses the encoder&apos;s 0/4095 wrap; re-centre the servo with the midpoint calibration first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the design&apos;s stroke is infeasible: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>over-flex: must be in [0, 1] rad, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 goal %2 for servo %3 outside its soft limits %4…%5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2): read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2): %3 outside %4…%5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rate: must be in (0, 10000] Hz, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: write failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>trials: must be 1…1000, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>poll rate: must be in (0, 5000] Hz, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>window must be in (0.05, 5] s and settle in [0.05, 10] s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>extension and flexion positions are both %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speed test cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>servo %1 did not move during trial %2 (torque, limits or wiring?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: write timed out: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>baud: must be &gt; 0, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot set %2 baud 8N1: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated hand: not open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated hand: device disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>firmware: the stroke is infeasible (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>over_flex: must be in [0, 1] rad, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>firmware: motor %1 position %2 outside its soft limits [%3, %4]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper solver: cos φ fell to %1 after %2 steps before the target pull</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper solver: NLopt failed at step %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper solver: non-finite exit angle at step %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper solver: target pull %1 m not reached within max_stroke = %2 rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key &apos;%1&apos; is not R, P or S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write the latency log (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>latency log: not open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>malformed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write the prediction log (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>prediction log: not open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replay %1: the log has no valid prediction (%2 malformed lines)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UDP %1:%2: cannot bind (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>datagram: %1 bytes, the limit is %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>datagram could not be read (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motor %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>id must be in [0, 253], got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>direction must be 1 or -1, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step_ref must be in [0, 4095], got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>theta_ref must be finite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>soft limits need 0 ≤ min_step ≤ max_step ≤ 4095, got [%1, %2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ_A0: must be a finite angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lever tip %1 m from the pulley rim at θ_A0 = %2 rad (required &gt; %3 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cos φ0 = %1 ≤ 0 at θ_A0 = %2 rad: the lever does not pull the tendon from here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target pull %1 m unreachable from θ_A0 = %2 rad: at most %3 m before cos φ reaches 0, the tip meets the pulley or the stroke exceeds max_stroke = %4 rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lever tip comes within %1 m of the pulley rim during the stroke (required &gt; %2 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cos φ falls to %1 during the stroke: the pull is not monotone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exit point leaves θ_B ∈ [−π/2, 0] during the stroke (θ_B from %1 to %2 rad)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step: must be a positive finite angle, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stroke: θ_A0 = %1, Δθ_A = %2 is not a stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step: %1 rad gives %2 samples, more than the limit %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::AnalysisPlots</name>
    <message>
        <source>cos φ threshold line of the Fig. 5 plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulling efficiency along the stroke (Fig. 5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>candidates (θ_A0 ↑ blue → orange)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optimum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cost J over the start angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>J</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stroke Δθ_A over the start angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δθ_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threshold cos φ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δθ_A from the start (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cos φ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ_A0 (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δθ_A (%1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::BusWorker</name>
    <message>
        <source>Not connected to the hand.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnected; torque switched off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The link failed during the scan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected: nothing to stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: torque off on every servo.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The link failed while logging: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Servo %1 is now ID %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Servo %1: the present position is now 2048.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed test: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::CalibrationPanel</name>
    <message>
        <source>Motor %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record extension</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Build calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog the finger to full extension first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog the finger onto the palm first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lever angle θ_A at the recorded extension (the reference pose)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ_A at extension</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Beyond Δθ_A so the finger presses on the palm (the firmware&apos;s 280 steps ≈ 0.43 rad)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drive both motors to θ_A0 (extension), then use Flexion for θ_A0 + Δθ_A + over-flex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Over-flex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>1. Give each servo its ID and run the midpoint calibration (Control table tab), one servo on the bus at a time. 2. Jog to extension and record, jog to flexion and record. 3. Build: the direction and soft limits follow. 4. Apply the design.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No position from motor %1 yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor %1: record extension and flexion first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor %1 calibrated: direction %2, soft limits %3…%4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No feasible design stroke to apply.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply design refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Driving to the design&apos;s extension θ_A0 = %1°.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>extension %1, flexion %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ID %1: step %2 ↔ θ_A %3°, direction %4, limits %5…%6</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::ComparePanel</name>
    <message>
        <source>Pin current as reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Current / reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cos φ0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δθ_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>J</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pin a design, then edit it: canvas ghost, dashed curves and this table compare.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (difference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ratios: current over reference, each at its optimal start angle.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::ControlTablePanel</name>
    <message>
        <source>Read all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Midpoint calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ID </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>new ID </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unlock, write the ID, lock at the new ID. Refused if the new ID already answers: have only this servo on the bus.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Torque off, wait until still, then the present position becomes 2048 (register 40 = 128).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Address</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Register</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EEPROM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RAM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EEPROM writes are done unlocked and locked again, only when the value differs, and are read back. Switch torque off before changing limits or the offset.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::ControlWorkspace</name>
    <message>
        <source>Stop recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A serial port (the bus adapter), a dextra-sim pseudo-terminal, or the simulated hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Torque off on every servo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Allow goals and torque again after an emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop cleared: switch torque on to move again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> steps/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>maximum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Register 41: 100 steps/s² per count; 0 = the servo&apos;s maximum</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Arrow keys: ←/→ jog the selected motor, ↑/↓ select motor 1/2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arrow-key step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scissors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Encoder positions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>position (steps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Commands</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sync-read rate of both servos (applies when polling restarts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected. The simulated hand is the default port.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Speed test running on servo %1 (%n trial(s)); Esc stops it.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Control table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to the simulated hand…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: switching torque off…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected: %1. Scanning…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ID %1 (model %2, firmware %3.%4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No servo answered on IDs 0–20. Check power, wiring and baud rate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Found %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Calibrated ID(s) %1 did not answer.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record to CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording to %1 (flushed every 50 ms).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timeouts %1 · checksum errors %2 · refused %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::DesignCanvas</name>
    <message>
        <source>O_A motor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>O_B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P_B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>to finger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulley centre: drag to move L and H</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lever tip: drag for R_A and θ_A0 (Shift: R_A only, Ctrl: θ_A0 only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulley rim: drag to change R_B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>φ = %1  (cos φ = %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no tangent: tip inside the pulley</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move pulley</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change R_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change start angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move lever tip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change R_B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>grid: mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>L = %1
H = %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R_A = %1
θ_A0 = %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R_B = %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dextra design</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::DesignModel</name>
    <message>
        <source>The stroke is infeasible.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::Language</name>
    <message>
        <source>System language</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::LatencyHistogram</name>
    <message>
        <source>throws</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Latency: prediction → hand at target (ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>≥%1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::MainWindow</name>
    <message>
        <source>Dextra designs (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x %1  y %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply selected result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimisation results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New design (the built hand, Table III)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trajectory CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export trajectory</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sweep CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export sweep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Firmware header…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export firmware header</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C header (*.h)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Canvas as PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export canvas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Canvas as SVG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SVG image (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plots as PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pin as reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pin the current design as the reference to compare against</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clear reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Optimise…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimise R_A, R_B, H, L on a worker thread</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the optimal &amp;start angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the optimal start angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Play stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit to view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Angles in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Degrees</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Radians</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes when Dextra Studio starts again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About Dextra Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About Dextra Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Dextra Studio&lt;/b&gt; %1&lt;br&gt;Design, control and play with the Dextra tendon-driven robotic hand.&lt;br&gt;Kinematics after the RO-MAN 2024 paper (Sec. III-B).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Main</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · J %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> · cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> · no feasible design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimise design (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1

%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The design has unsaved changes. Save them?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] — Dextra Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cos φ0 %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δθ_A %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>J %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No feasible stroke to export: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::OptimizeDialog</name>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimise design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters that vary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lower bound</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>upper bound</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bounds around the current design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constraints along the optimal stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cos φ at least</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Δθ_A at most</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tip–pulley clearance at least</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>NLopt algorithm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max evaluations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start-angle grid per evaluation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluation %1 of %2, best J %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Evaluation %1 of %2, no feasible design yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not run: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled after %1 evaluations. %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No design met every constraint (%1 evaluations). %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done: J %1 → %2 in %3 evaluations. %4</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::ParameterPanel</name>
    <message>
        <source>R_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R_B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>H</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>L</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ_A0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target pull ΔL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>γ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ_min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ_max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>min clearance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step δθ_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optimum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exact (closed form)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper (stepwise, Eq. 9)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow the sweep&apos;s optimal start angle; untick (or drag the lever) to choose it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mechanism</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lever R_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulley R_B</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulley height H</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pulley offset L</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start angle θ_A0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Optimisation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target pull ΔL</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Weight γ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Candidates k</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range θ_min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range θ_max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Min clearance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Solver</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper step δθ_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stroke (from the core)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change candidates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change solver</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the optimal start angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the start angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ_A0 %1 · Δθ_A %2&lt;br&gt;cos φ0 %3 · cos φ end %4 · min %5&lt;br&gt;J %6 · pulled %7&lt;br&gt;min clearance %8 · stroke time %9</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper method − exact: Δθ_A %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>full sweep running… (showing a quick exact preview)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::PlayWorkspace</name>
    <message>
        <source>R</source>
        <comment>rock, one letter</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P</source>
        <comment>paper, one letter</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S</source>
        <comment>scissors, one letter</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>scissors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hand wins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tie</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>you win</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>You (detected)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vote</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Game</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tie or beat (paper)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Always beat</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Always tie</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Random (fair)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Policy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tie or beat: probability that the hand beats rather than ties</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P(beat)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vote window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plurality (ties: newest)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Absolute (more than half)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Majority</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold-off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Min. confidence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New game</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predictions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys R / P / S play by hand.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Listen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UDP port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay log…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay a prediction log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prediction logs (*.log *.txt);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Servo bus</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gesture firmware (ESP32)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>/dev/ttyACM0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log latency to CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One line per throw, written as it happens</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Latency log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no file chosen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exhibition mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Idle after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the serial port of the hand first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show me your hand!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>confidence %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#%1  %2 → %3  (%4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prediction → command: mean %1, max %2 (%3 throws)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Command → at target: mean %1, p95 %2.  Total: mean %3, p95 %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand: not connected (keys still vote).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand: not connected — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand: connected — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand: connection lost, reconnecting (torque off until it is back) — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 votes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>·</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand %1 · Ties %2 · You %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Messages %1: valid %2, malformed %3, unknown symbol %4, no hand %5; low confidence %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Listening on UDP port %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::ServoPanel</name>
    <message>
        <source>Torque</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Extension</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lever angle θ_A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voltage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Soft limits</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Jog by %n step(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Drag to set the goal; released positions are sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor %1 (ID %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 … %2 steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to step %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 steps/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 °C</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::SpeedTestPanel</name>
    <message>
        <source>Run speed test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor 1 (ID 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor 2 (ID 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flexion then extension, N times, between the motor&apos;s extension and flexion goals. Esc stops it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normalised flex signal, mean ± std over the trials (Fig. 9)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time since the command (ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flexion (0–1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>± std</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Extension</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean (ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Std (ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Thresholds: flexion from 5 % to 95 % of the flex signal, extension from 95 % to 5 %; latency from the encoder (√d extrapolation of the first motion).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Response latency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Extension latency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flexion (limit to limit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Extension (limit to limit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Backlash latency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor travel, flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Motor travel, extension</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed test done: latency %1 ms, flexion %2 ms, extension %3 ms.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed test done (no flex sensor): latency %1 ms.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export speed test</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export speed-test plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::StrokePreview</name>
    <message>
        <source>Lever position along the stroke</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play the stroke at the servo&apos;s predicted speed (slowed down)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> slower</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No stroke to preview: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ_A %1 (+%2) · pulled %3 of %4 · cos φ %5
Predicted stroke time %6 (motion %7 + latency %8, ST3025 at 12 V)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::SymbolDisplay</name>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scissors</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::play</name>
    <message>
        <source>window: must be in [%1, %2], got %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>beat probability: must be in [0, 1], got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hold-off: must be in [0, 10] s, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>minimum confidence: must be in [0, 1], got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>idle reset: must be in [0, 3600] s, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>over-flex: must be in [0, 1] rad, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>theta_A0: must be finite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>design: no feasible stroke (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stroke from theta_A0 = %1 rad is infeasible: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>extension</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motor %1 (servo %2): %3 position %4 is outside its soft limits [%5, %6]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>motors: both use servo ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no hand (&quot;%1&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>symbol: unknown &quot;%1&quot; (expected rock, paper or scissors)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>confidence: must be in [0, 1], got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t: must be a finite number ≥ 0 (ms), got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a JSON object (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>symbol: a string is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>confidence: must be a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t: must be a number (ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty message</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>text form: expected &quot;symbol [confidence [t]]&quot;, got %1 fields</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>symbol: &quot;%1&quot; is not a word</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>confidence: &quot;%1&quot; is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>t: &quot;%1&quot; is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>message: %1 bytes, the limit is %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>message contains a NUL byte</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>line %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time: expected milliseconds ≥ 0, got &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time: %1 ms is before the previous line&apos;s %2 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot open the prediction log (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 bytes, the limit for a prediction log is %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::play::BusHandOutput</name>
    <message>
        <source>%1: servo %2 does not answer (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not connected</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::play::GestureOutput</name>
    <message>
        <source>%1: cannot open (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: write failed (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>dextra::play::PlaySession</name>
    <message>
        <source>no output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped before arrival</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Design and control the Dextra hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design file to open</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>units</name>
    <message>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
