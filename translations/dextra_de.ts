<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>dextra</name>
    <message>
        <source>cos φ0: must be in [−1, 1], got %1</source>
        <translation>cos φ0: muss in [−1, 1] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>cos φ0 never reaches %1 for θ_A0 in [%2, %3] rad</source>
        <translation>cos φ0 erreicht %1 für θ_A0 in [%2, %3] rad nie</translation>
    </message>
    <message>
        <source>reference: %1</source>
        <translation>Referenz: %1</translation>
    </message>
    <message>
        <source>candidate: %1</source>
        <translation>Kandidat: %1</translation>
    </message>
    <message>
        <source>must be a finite number, got %1</source>
        <translation>muss eine endliche Zahl sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be &gt; 0 m, got %1</source>
        <translation>muss &gt; 0 m sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be at most %1 m, got %2</source>
        <translation>darf höchstens %1 m sein, ist aber %2</translation>
    </message>
    <message>
        <source>must be within ±%1 m</source>
        <translation>muss innerhalb von ±%1 m liegen</translation>
    </message>
    <message>
        <source>theta_min..theta_max: empty start-angle range (%1 &gt; %2)</source>
        <translation>theta_min..theta_max: leerer Startwinkelbereich (%1 &gt; %2)</translation>
    </message>
    <message>
        <source>theta_min..theta_max: range wider than one turn (%1 rad)</source>
        <translation>theta_min..theta_max: Bereich größer als eine Umdrehung (%1 rad)</translation>
    </message>
    <message>
        <source>must be in [0, %1], got %2</source>
        <translation>muss in [0, %1] liegen, ist aber %2</translation>
    </message>
    <message>
        <source>must be in [%1, %2], got %3</source>
        <translation>muss in [%1, %2] liegen, ist aber %3</translation>
    </message>
    <message>
        <source>must be in [%1, %2] rad, got %3</source>
        <translation>muss in [%1, %2] rad liegen, ist aber %3</translation>
    </message>
    <message>
        <source>must be in (0, 2π] rad, got %1</source>
        <translation>muss in (0, 2π] rad liegen, ist aber %1</translation>
    </message>
    <message>
        <source>must be ≥ 0 m, got %1</source>
        <translation>muss ≥ 0 m sein, ist aber %1</translation>
    </message>
    <message>
        <source>missing (a number is required)</source>
        <translation>fehlt (eine Zahl ist erforderlich)</translation>
    </message>
    <message>
        <source>must be a number, got %1</source>
        <translation>muss eine Zahl sein, ist aber %1</translation>
    </message>
    <message>
        <source>must be finite</source>
        <translation>muss endlich sein</translation>
    </message>
    <message>
        <source>must be an integer in [%1, %2], got %3</source>
        <translation>muss eine ganze Zahl in [%1, %2] sein, ist aber %3</translation>
    </message>
    <message>
        <source>missing (a string is required)</source>
        <translation>fehlt (eine Zeichenkette ist erforderlich)</translation>
    </message>
    <message>
        <source>must be a string, got %1</source>
        <translation>muss eine Zeichenkette sein, ist aber %1</translation>
    </message>
    <message>
        <source>line %1, column %2</source>
        <translation>Zeile %1, Spalte %2</translation>
    </message>
    <message>
        <source>not valid JSON at %1: %2</source>
        <translation>kein gültiges JSON bei %1: %2</translation>
    </message>
    <message>
        <source>format: expected &quot;%1&quot;, got &quot;%2&quot;</source>
        <translation>format: „%1“ erwartet, aber „%2“ erhalten</translation>
    </message>
    <message>
        <source>version: %1 is newer than this program reads (%2); update Dextra Studio</source>
        <translation>version: %1 ist neuer als die von diesem Programm lesbare Version (%2); bitte Dextra Studio aktualisieren</translation>
    </message>
    <message>
        <source>solver: expected &quot;exact&quot; or &quot;paper&quot;, got &quot;%1&quot;</source>
        <translation>solver: „exact“ oder „paper“ erwartet, aber „%1“ erhalten</translation>
    </message>
    <message>
        <source>motors: must be an array, got %1</source>
        <translation>motors: muss ein Array sein, ist aber %1</translation>
    </message>
    <message>
        <source>motors[%1]: must be an object, got %2</source>
        <translation>motors[%1]: muss ein Objekt sein, ist aber %2</translation>
    </message>
    <message>
        <source>motors[%1].id: %2 is used twice</source>
        <translation>motors[%1].id: %2 wird doppelt verwendet</translation>
    </message>
    <message>
        <source>%1: cannot open (%2)</source>
        <translation>%1: kann nicht geöffnet werden (%2)</translation>
    </message>
    <message>
        <source>%1: cannot write (%2)</source>
        <translation>%1: kann nicht geschrieben werden (%2)</translation>
    </message>
    <message>
        <source>%1: write failed (%2)</source>
        <translation>%1: Schreiben fehlgeschlagen (%2)</translation>
    </message>
    <message>
        <source>%1: could not finish writing (%2)</source>
        <translation>%1: Schreiben konnte nicht abgeschlossen werden (%2)</translation>
    </message>
    <message>
        <source>converged</source>
        <translation>konvergiert</translation>
    </message>
    <message>
        <source>target cost reached</source>
        <translation>Zielkosten erreicht</translation>
    </message>
    <message>
        <source>converged (cost tolerance)</source>
        <translation>konvergiert (Kostentoleranz)</translation>
    </message>
    <message>
        <source>converged (parameter tolerance)</source>
        <translation>konvergiert (Parametertoleranz)</translation>
    </message>
    <message>
        <source>evaluation limit reached</source>
        <translation>Auswertungsgrenze erreicht</translation>
    </message>
    <message>
        <source>time limit reached</source>
        <translation>Zeitlimit erreicht</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>stopped (NLopt code %1)</source>
        <translation>angehalten (NLopt-Code %1)</translation>
    </message>
    <message>
        <source>algorithm: unknown &apos;%1&apos; (one of %2)</source>
        <translation>algorithm: unbekannt ‚%1‘ (erlaubt: %2)</translation>
    </message>
    <message>
        <source>%1 bounds: need finite lower &lt; upper, got [%2, %3]</source>
        <translation>%1-Grenzen: endliche untere &lt; obere Grenze erforderlich, erhalten [%2, %3]</translation>
    </message>
    <message>
        <source>%1 bounds: lower bound must be &gt; 0 m, got %2</source>
        <translation>%1-Grenzen: untere Grenze muss &gt; 0 m sein, ist aber %2</translation>
    </message>
    <message>
        <source>variables: choose at least one of R_A, R_B, H, L to vary</source>
        <translation>variables: mindestens einen von R_A, R_B, H, L zum Variieren auswählen</translation>
    </message>
    <message>
        <source>max_evaluations: must be in [1, 1000000], got %1</source>
        <translation>max_evaluations: muss in [1, 1000000] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>inner_candidates: must be in [2, 100000], got %1</source>
        <translation>inner_candidates: muss in [2, 100000] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>constraints: need min cos φ ≤ 1, max stroke &gt; 0 and a finite clearance, got %1, %2, %3</source>
        <translation>constraints: erforderlich sind min. cos φ ≤ 1, max. Hub &gt; 0 und ein endlicher Abstand, erhalten %1, %2, %3</translation>
    </message>
    <message>
        <source>NLopt failed: %1</source>
        <translation>NLopt fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>no design met every constraint</source>
        <translation>kein Entwurf erfüllte alle Nebenbedingungen</translation>
    </message>
    <message>
        <source>goal %1 for servo %2 refused: emergency stop is active</source>
        <translation>Ziel %1 für Servo %2 abgelehnt: Not-Aus ist aktiv</translation>
    </message>
    <message>
        <source>broadcast goal %1 outside the encoder range 0…4095; not sent</source>
        <translation>Broadcast-Ziel %1 außerhalb des Encoder-Bereichs 0…4095; nicht gesendet</translation>
    </message>
    <message>
        <source>broadcast goal %1 outside servo %2&apos;s soft limits %3…%4; not sent</source>
        <translation>Broadcast-Ziel %1 außerhalb der Software-Grenzen %3…%4 von Servo %2; nicht gesendet</translation>
    </message>
    <message>
        <source>goal %1 for servo %2 outside its soft limits %3…%4 (%5); not sent</source>
        <translation>Ziel %1 für Servo %2 außerhalb seiner Software-Grenzen %3…%4 (%5); nicht gesendet</translation>
    </message>
    <message>
        <source>malformed packet (%1 bytes); not sent</source>
        <translation>fehlerhaftes Paket (%1 Bytes); nicht gesendet</translation>
    </message>
    <message>
        <source>write of half the goal-position register for servo %1; not sent</source>
        <translation>Schreiben nur der Hälfte des Zielpositionsregisters von Servo %1; nicht gesendet</translation>
    </message>
    <message>
        <source>torque on for servo %1 refused: emergency stop is active</source>
        <translation>Einschalten des Drehmoments für Servo %1 abgelehnt: Not-Aus ist aktiv</translation>
    </message>
    <message>
        <source>write without address; not sent</source>
        <translation>Schreiben ohne Adresse; nicht gesendet</translation>
    </message>
    <message>
        <source>sync write without address; not sent</source>
        <translation>Sync-Write ohne Adresse; nicht gesendet</translation>
    </message>
    <message>
        <source>sync write with ragged records; not sent</source>
        <translation>Sync-Write mit ungleich langen Datensätzen; nicht gesendet</translation>
    </message>
    <message>
        <source>servo %1 did not answer within %2 ms (%3 attempts)</source>
        <translation>Servo %1 hat nicht innerhalb von %2 ms geantwortet (%3 Versuche)</translation>
    </message>
    <message>
        <source>id: %1 outside 0…253</source>
        <translation>id: %1 außerhalb von 0…253</translation>
    </message>
    <message>
        <source>read of %1 bytes at %2: outside the control table</source>
        <translation>Lesen von %1 Bytes bei %2: außerhalb der Steuertabelle</translation>
    </message>
    <message>
        <source>sync write: every record must hold %1 bytes and the frame ≤ 250</source>
        <translation>Sync-Write: jeder Datensatz muss %1 Bytes enthalten und der Rahmen ≤ 250 sein</translation>
    </message>
    <message>
        <source>sync read of %1 servos: 1…30 allowed</source>
        <translation>Sync-Read von %1 Servos: 1…30 erlaubt</translation>
    </message>
    <message>
        <source>%1: %2 cannot be encoded</source>
        <translation>%1: %2 kann nicht kodiert werden</translation>
    </message>
    <message>
        <source>servo %1: %2 written but the EEPROM lock failed: %3</source>
        <translation>Servo %1: %2 geschrieben, aber die EEPROM-Sperre ist fehlgeschlagen: %3</translation>
    </message>
    <message>
        <source>servo %1: %2 reads back %3 after writing %4</source>
        <translation>Servo %1: %2 liest nach dem Schreiben von %4 den Wert %3 zurück</translation>
    </message>
    <message>
        <source>speed %1 (0…32767) or acceleration %2 (0…254) out of range</source>
        <translation>Geschwindigkeit %1 (0…32767) oder Beschleunigung %2 (0…254) außerhalb des Bereichs</translation>
    </message>
    <message>
        <source>speed %1 or acceleration %2 out of range</source>
        <translation>Geschwindigkeit %1 oder Beschleunigung %2 außerhalb des Bereichs</translation>
    </message>
    <message>
        <source>torque on refused: servo %1 is at step %2, %3</source>
        <translation>Einschalten des Drehmoments abgelehnt: Servo %1 steht auf Schritt %2, %3</translation>
    </message>
    <message>
        <source>servo %1: short feedback block</source>
        <translation>Servo %1: Rückmeldeblock zu kurz</translation>
    </message>
    <message>
        <source>id %1 is already used by another servo on the bus; refused</source>
        <translation>ID %1 wird bereits von einem anderen Servo am Bus verwendet; abgelehnt</translation>
    </message>
    <message>
        <source>servo now at id %1 did not confirm the EEPROM lock: %2</source>
        <translation>Servo mit der neuen ID %1 hat die EEPROM-Sperre nicht bestätigt: %2</translation>
    </message>
    <message>
        <source>servo %1 kept moving; hold it still for the calibration</source>
        <translation>Servo %1 hat sich weiter bewegt; für die Kalibrierung stillhalten</translation>
    </message>
    <message>
        <source>servo %1 reads %2 after midpoint calibration, expected 2048 ± 3</source>
        <translation>Servo %1 liest nach der Mittelpunkt-Kalibrierung %2, erwartet 2048 ± 3</translation>
    </message>
    <message>
        <source>emergency stop could not be sent: %1</source>
        <translation>Not-Aus konnte nicht gesendet werden: %1</translation>
    </message>
    <message numerus="yes">
        <source>emergency stop sent; servo(s) %1 did not confirm torque off</source>
        <translation>
            <numerusform>Not-Aus gesendet; Servo %1 hat das Abschalten des Drehmoments nicht bestätigt</numerusform>
            <numerusform>Not-Aus gesendet; Servos %1 haben das Abschalten des Drehmoments nicht bestätigt</numerusform>
        </translation>
    </message>
    <message>
        <source>reference angle: must be finite</source>
        <translation>Referenzwinkel: muss endlich sein</translation>
    </message>
    <message>
        <source>flexion step %1 and extension step %2 are only %3 steps apart (at least 10 needed)</source>
        <translation>Beugeschritt %1 und Streckschritt %2 liegen nur %3 Schritte auseinander (mindestens 10 nötig)</translation>
    </message>
    <message>
        <source>margin: %1 outside 0…1000 steps</source>
        <translation>Rand: %1 außerhalb von 0…1000 Schritten</translation>
    </message>
    <message>
        <source>the travel %1…%2 (with the %3-step margin) crosses the encoder&apos;s 0/4095 wrap; re-centre the servo with the midpoint calibration first</source>
        <translation>der Verfahrweg %1…%2 (mit %3 Schritten Rand) überschreitet den 0/4095-Überlauf des Encoders; den Servo zuerst mit der Mittelpunkt-Kalibrierung zentrieren</translation>
    </message>
    <message>
        <source>the design&apos;s stroke is infeasible: %1</source>
        <translation>der Hub des Entwurfs ist nicht realisierbar: %1</translation>
    </message>
    <message>
        <source>over-flex: must be in [0, 1] rad, got %1</source>
        <translation>Überbeugung: muss in [0, 1] rad liegen, ist aber %1</translation>
    </message>
    <message>
        <source>%1 goal %2 for servo %3 outside its soft limits %4…%5</source>
        <translation>%1-Ziel %2 für Servo %3 außerhalb seiner Software-Grenzen %4…%5</translation>
    </message>
    <message>
        <source>%1 (%2): read-only</source>
        <translation>%1 (%2): schreibgeschützt</translation>
    </message>
    <message>
        <source>%1 (%2): %3 outside %4…%5</source>
        <translation>%1 (%2): %3 außerhalb von %4…%5</translation>
    </message>
    <message>
        <source>rate: must be in (0, 10000] Hz, got %1</source>
        <translation>Rate: muss in (0, 10000] Hz liegen, ist aber %1</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1: kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>%1: write failed: %2</source>
        <translation>%1: Schreiben fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>trials: must be 1…1000, got %1</source>
        <translation>Versuche: muss 1…1000 sein, ist aber %1</translation>
    </message>
    <message>
        <source>poll rate: must be in (0, 5000] Hz, got %1</source>
        <translation>Abfragerate: muss in (0, 5000] Hz liegen, ist aber %1</translation>
    </message>
    <message>
        <source>window must be in (0.05, 5] s and settle in [0.05, 10] s</source>
        <translation>Fenster muss in (0.05, 5] s und Einschwingzeit in [0.05, 10] s liegen</translation>
    </message>
    <message>
        <source>extension and flexion positions are both %1</source>
        <translation>Streck- und Beugeposition sind beide %1</translation>
    </message>
    <message>
        <source>speed test cancelled</source>
        <translation>Geschwindigkeitstest abgebrochen</translation>
    </message>
    <message>
        <source>servo %1 did not move during trial %2 (torque, limits or wiring?)</source>
        <translation>Servo %1 hat sich in Versuch %2 nicht bewegt (Drehmoment, Grenzen oder Verkabelung?)</translation>
    </message>
    <message>
        <source>no device</source>
        <translation>kein Gerät</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1: kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>%1: not open</source>
        <translation>%1: nicht geöffnet</translation>
    </message>
    <message>
        <source>%1: write timed out: %2</source>
        <translation>%1: Zeitüberschreitung beim Schreiben: %2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>baud: must be &gt; 0, got %1</source>
        <translation>baud: muss &gt; 0 sein, ist aber %1</translation>
    </message>
    <message>
        <source>%1: cannot set %2 baud 8N1: %3</source>
        <translation>%1: %2 Baud 8N1 kann nicht eingestellt werden: %3</translation>
    </message>
    <message>
        <source>simulated hand: not open</source>
        <translation>simulierte Hand: nicht geöffnet</translation>
    </message>
    <message>
        <source>simulated hand: device disconnected</source>
        <translation>simulierte Hand: Gerät getrennt</translation>
    </message>
    <message>
        <source>paper solver: cos φ fell to %1 after %2 steps before the target pull</source>
        <translation>Paper-Löser: cos φ fiel nach %2 Schritten auf %1, bevor der Ziel-Zug erreicht war</translation>
    </message>
    <message>
        <source>paper solver: NLopt failed at step %1 (%2)</source>
        <translation>Paper-Löser: NLopt bei Schritt %1 fehlgeschlagen (%2)</translation>
    </message>
    <message>
        <source>paper solver: non-finite exit angle at step %1</source>
        <translation>Paper-Löser: nicht endlicher Austrittswinkel bei Schritt %1</translation>
    </message>
    <message>
        <source>paper solver: target pull %1 m not reached within max_stroke = %2 rad</source>
        <translation>Paper-Löser: Ziel-Zug %1 m innerhalb von max_stroke = %2 rad nicht erreicht</translation>
    </message>
    <message>
        <source>key &apos;%1&apos; is not R, P or S</source>
        <translation>Taste ‚%1‘ ist nicht R, P oder S</translation>
    </message>
    <message>
        <source>malformed: %1</source>
        <translation>fehlerhaft: %1</translation>
    </message>
    <message>
        <source>%1: cannot write the prediction log (%2)</source>
        <translation>%1: Vorhersageprotokoll kann nicht geschrieben werden (%2)</translation>
    </message>
    <message>
        <source>prediction log: not open</source>
        <translation>Vorhersageprotokoll: nicht geöffnet</translation>
    </message>
    <message>
        <source>replay %1: the log has no valid prediction (%2 malformed lines)</source>
        <translation>Wiedergabe %1: das Protokoll enthält keine gültige Vorhersage (%2 fehlerhafte Zeilen)</translation>
    </message>
    <message>
        <source>UDP %1:%2: cannot bind (%3)</source>
        <translation>UDP %1:%2: Binden nicht möglich (%3)</translation>
    </message>
    <message>
        <source>datagram: %1 bytes, the limit is %2</source>
        <translation>Datagramm: %1 Bytes, die Grenze ist %2</translation>
    </message>
    <message>
        <source>datagram could not be read (%1)</source>
        <translation>Datagramm konnte nicht gelesen werden (%1)</translation>
    </message>
    <message>
        <source>motor %1: %2</source>
        <translation>Motor %1: %2</translation>
    </message>
    <message>
        <source>id must be in [0, 253], got %1</source>
        <translation>id muss in [0, 253] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>direction must be 1 or -1, got %1</source>
        <translation>direction muss 1 oder -1 sein, ist aber %1</translation>
    </message>
    <message>
        <source>step_ref must be in [0, 4095], got %1</source>
        <translation>step_ref muss in [0, 4095] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>theta_ref must be finite</source>
        <translation>theta_ref muss endlich sein</translation>
    </message>
    <message>
        <source>soft limits need 0 ≤ min_step ≤ max_step ≤ 4095, got [%1, %2]</source>
        <translation>Software-Grenzen erfordern 0 ≤ min_step ≤ max_step ≤ 4095, erhalten [%1, %2]</translation>
    </message>
    <message>
        <source>θ_A0: must be a finite angle</source>
        <translation>θ_A0: muss ein endlicher Winkel sein</translation>
    </message>
    <message>
        <source>lever tip %1 m from the pulley rim at θ_A0 = %2 rad (required &gt; %3 m)</source>
        <translation>Hebelspitze bei θ_A0 = %2 rad nur %1 m vom Rollenrand entfernt (erforderlich &gt; %3 m)</translation>
    </message>
    <message>
        <source>cos φ0 = %1 ≤ 0 at θ_A0 = %2 rad: the lever does not pull the tendon from here</source>
        <translation>cos φ0 = %1 ≤ 0 bei θ_A0 = %2 rad: der Hebel zieht die Sehne von hier aus nicht</translation>
    </message>
    <message>
        <source>target pull %1 m unreachable from θ_A0 = %2 rad: at most %3 m before cos φ reaches 0, the tip meets the pulley or the stroke exceeds max_stroke = %4 rad</source>
        <translation>Ziel-Zug %1 m von θ_A0 = %2 rad aus nicht erreichbar: höchstens %3 m, bevor cos φ 0 erreicht, die Spitze die Rolle berührt oder der Hub max_stroke = %4 rad überschreitet</translation>
    </message>
    <message>
        <source>lever tip comes within %1 m of the pulley rim during the stroke (required &gt; %2 m)</source>
        <translation>Hebelspitze kommt während des Hubs bis auf %1 m an den Rollenrand heran (erforderlich &gt; %2 m)</translation>
    </message>
    <message>
        <source>cos φ falls to %1 during the stroke: the pull is not monotone</source>
        <translation>cos φ fällt während des Hubs auf %1: der Zug ist nicht monoton</translation>
    </message>
    <message>
        <source>exit point leaves θ_B ∈ [−π/2, 0] during the stroke (θ_B from %1 to %2 rad)</source>
        <translation>Austrittspunkt verlässt während des Hubs θ_B ∈ [−π/2, 0] (θ_B von %1 bis %2 rad)</translation>
    </message>
    <message>
        <source>step: must be a positive finite angle, got %1</source>
        <translation>step: muss ein positiver endlicher Winkel sein, ist aber %1</translation>
    </message>
    <message>
        <source>stroke: θ_A0 = %1, Δθ_A = %2 is not a stroke</source>
        <translation>stroke: θ_A0 = %1, Δθ_A = %2 ist kein Hub</translation>
    </message>
    <message>
        <source>step: %1 rad gives %2 samples, more than the limit %3</source>
        <translation>step: %1 rad ergibt %2 Abtastwerte, mehr als die Grenze %3</translation>
    </message>
    <message>
        <source>catch-up: must be in [0, 10] s, got %1</source>
        <translation>Aufholzeit: muss in [0, 10] s liegen, ist aber %1</translation>
    </message>
    <message>
        <source>real-time priority: must be in 1…99, got %1</source>
        <translation>Echtzeitpriorität: muss in 1…99 liegen, ist aber %1</translation>
    </message>
    <message>
        <source>real-time scheduling (SCHED_FIFO %1) refused: %2</source>
        <translation>Echtzeit-Scheduling (SCHED_FIFO %1) abgelehnt: %2</translation>
    </message>
    <message>
        <source>real-time scheduling is only supported on Linux</source>
        <translation>Echtzeit-Scheduling wird nur unter Linux unterstützt</translation>
    </message>
    <message>
        <source>flex channel: must be 0, 1 or −1, got %1</source>
        <translation>Beugesensor-Kanal: muss 0, 1 oder −1 sein, ist aber %1</translation>
    </message>
    <message>
        <source>no flex samples during trial %1 (did the flex sensor stop streaming?)</source>
        <translation>keine Beugesensor-Messwerte in Versuch %1 (hat der Beugesensor aufgehört zu senden?)</translation>
    </message>
    <message>
        <source>trial %1: the flex signal did not go %2 % → %3 % → %2 % (is the sensor on motor %4&apos;s finger, and the right column?)</source>
        <translation>Versuch %1: das Beugesignal verlief nicht %2 % → %3 % → %2 % (sitzt der Sensor am Finger von Motor %4, und ist es die richtige Spalte?)</translation>
    </message>
    <message>
        <source>%1: the baud rate cannot be changed (asked for %2)</source>
        <translation>%1: die Baudrate kann nicht geändert werden (angefordert: %2)</translation>
    </message>
    <message>
        <source>%1: cannot set %2 baud: %3</source>
        <translation>%1: %2 Baud kann nicht eingestellt werden: %3</translation>
    </message>
    <message>
        <source>extension</source>
        <translation>Streckung</translation>
    </message>
    <message>
        <source>flexion</source>
        <translation>Beugung</translation>
    </message>
    <message>
        <source>motors: both use servo ID %1</source>
        <translation>motors: beide verwenden die Servo-ID %1</translation>
    </message>
    <message>
        <source>%1: not connected</source>
        <translation>%1: nicht verbunden</translation>
    </message>
    <message>
        <source>baud index: %1 outside 0…7</source>
        <translation>Baud-Index: %1 außerhalb von 0…7</translation>
    </message>
    <message>
        <source>servo %1 switched to %2 baud, but the link cannot follow: %3</source>
        <translation>Servo %1 hat auf %2 Baud umgestellt, aber die Verbindung kann nicht folgen: %3</translation>
    </message>
    <message>
        <source>servo %1 answers neither at the old rate nor at %2 baud after the baud change: scan with every baud rate</source>
        <translation>Servo %1 antwortet nach der Baudratenänderung weder mit der alten Rate noch mit %2 Baud: mit allen Baudraten scannen</translation>
    </message>
    <message>
        <source>a trial whose motor travel was not timed, or with a timing more than %1 × max(1.4826 · MAD, %2 ms) from the median of the timed trials, is excluded from the summary</source>
        <translation>ein Versuch, dessen Motorweg nicht gemessen wurde oder dessen Zeit mehr als %1 × max(1,4826 · MAD, %2 ms) vom Median der gemessenen Versuche abweicht, wird nicht in die Zusammenfassung aufgenommen</translation>
    </message>
    <message>
        <source>motor flexion not timed</source>
        <translation>Motorbeugung nicht gemessen</translation>
    </message>
    <message>
        <source>motor extension not timed</source>
        <translation>Motorstreckung nicht gemessen</translation>
    </message>
    <message>
        <source>%1 (the servo did not settle at its goal within the window)</source>
        <translation>%1 (der Servo kam innerhalb des Zeitfensters nicht am Ziel zur Ruhe)</translation>
    </message>
    <message>
        <source>latency</source>
        <translation>Latenz</translation>
    </message>
    <message>
        <source>extension latency</source>
        <translation>Streckungslatenz</translation>
    </message>
    <message>
        <source>motor flexion</source>
        <translation>Motorbeugung</translation>
    </message>
    <message>
        <source>motor extension</source>
        <translation>Motorstreckung</translation>
    </message>
    <message>
        <source>backlash</source>
        <translation>Spiel</translation>
    </message>
    <message>
        <source>%1 %2 ms is %3 ms from the median %4 ms (limit %5 ms)</source>
        <translation>%1 %2 ms liegt %3 ms vom Median %4 ms entfernt (Grenze %5 ms)</translation>
    </message>
    <message>
        <source>Beyond Δθ_A so the finger presses on the palm (the firmware header uses %1°)</source>
        <translation>Über Δθ_A hinaus, damit der Finger auf die Handfläche drückt (der Firmware-Header verwendet %1°)</translation>
    </message>
    <message>
        <source>the design has no feasible stroke: %1</source>
        <translation>das Design hat keinen machbaren Hub: %1</translation>
    </message>
    <message>
        <source>no servo of the recording has an intact sample</source>
        <translation>kein Servo der Aufzeichnung hat eine intakte Messung</translation>
    </message>
    <message>
        <source>%1: line %2: %3</source>
        <translation>%1: Zeile %2: %3</translation>
    </message>
    <message>
        <source>expected %1 fields, got %2</source>
        <translation>%1 Felder erwartet, %2 gefunden</translation>
    </message>
    <message>
        <source>column %1: expected 0 or 1, got &apos;%2&apos;</source>
        <translation>Spalte %1: 0 oder 1 erwartet, &apos;%2&apos; gefunden</translation>
    </message>
    <message>
        <source>column %1 is empty</source>
        <translation>Spalte %1 ist leer</translation>
    </message>
    <message>
        <source>column %1 holds a value for a sample marked lost</source>
        <translation>Spalte %1 hat einen Wert für eine als verloren markierte Messung</translation>
    </message>
    <message>
        <source>column %1: &apos;%2&apos; is not a number</source>
        <translation>Spalte %1: &apos;%2&apos; ist keine Zahl</translation>
    </message>
    <message>
        <source>%1: the file is empty</source>
        <translation>%1: die Datei ist leer</translation>
    </message>
    <message>
        <source>%1: not a Dextra log: it holds binary data</source>
        <translation>%1: kein Dextra-Log: die Datei enthält Binärdaten</translation>
    </message>
    <message>
        <source>not a Dextra log (expected &apos;# dextra-log 1&apos;, got &apos;%1&apos;)</source>
        <translation>kein Dextra-Log (&apos;# dextra-log 1&apos; erwartet, &apos;%1&apos; gefunden)</translation>
    </message>
    <message>
        <source>the version &apos;%1&apos; is not a number</source>
        <translation>die Version &apos;%1&apos; ist keine Zahl</translation>
    </message>
    <message>
        <source>dextra-log version %1; this build reads version %2</source>
        <translation>dextra-log Version %1; diese Version liest Version %2</translation>
    </message>
    <message>
        <source>%1: the file ends in its header (no column line)</source>
        <translation>%1: die Datei endet im Kopf (keine Spaltenzeile)</translation>
    </message>
    <message>
        <source>a calibration line that cannot be read: &apos;%1&apos;</source>
        <translation>eine Kalibrierzeile, die sich nicht lesen lässt: &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the design cannot be read: %1</source>
        <translation>das Design lässt sich nicht lesen: %1</translation>
    </message>
    <message>
        <source>expected the column line &apos;time_s,…,event&apos;, got &apos;%1&apos;</source>
        <translation>Spaltenzeile &apos;time_s,…,event&apos; erwartet, &apos;%1&apos; gefunden</translation>
    </message>
    <message>
        <source>column %1 has no name</source>
        <translation>Spalte %1 hat keinen Namen</translation>
    </message>
    <message>
        <source>the column &apos;%1&apos; stands twice</source>
        <translation>die Spalte &apos;%1&apos; steht doppelt</translation>
    </message>
    <message>
        <source>servo %1 has no ok or position column</source>
        <translation>Servo %1 hat keine ok- oder position-Spalte</translation>
    </message>
    <message>
        <source>%1: reading was cancelled</source>
        <translation>%1: Lesen abgebrochen</translation>
    </message>
    <message>
        <source>a row after the summary</source>
        <translation>eine Zeile nach der Zusammenfassung</translation>
    </message>
    <message>
        <source>time %1 s does not come after %2 s</source>
        <translation>Zeit %1 s liegt nicht nach %2 s</translation>
    </message>
    <message>
        <source>jog of servo %1 not sent: its goal could not be read (%2)</source>
        <translation>Tippbewegung von Servo %1 nicht gesendet: sein Ziel ließ sich nicht lesen (%2)</translation>
    </message>
    <message>
        <source>jog of servo %1 not sent: torque is off, nothing would move; switch torque on first</source>
        <translation>Tippbewegung von Servo %1 nicht gesendet: das Drehmoment ist aus, nichts würde sich bewegen; zuerst das Drehmoment einschalten</translation>
    </message>
    <message>
        <source>cannot create a temporary folder (%1)</source>
        <translation>kann keinen temporären Ordner anlegen (%1)</translation>
    </message>
    <message>
        <source>%1: dxflib cannot write</source>
        <translation>%1: dxflib kann nicht schreiben</translation>
    </message>
    <message>
        <source>%1: cannot read back (%2)</source>
        <translation>%1: kann nicht zurückgelesen werden (%2)</translation>
    </message>
    <message>
        <source>cannot be made: %1 (%2 mm, needs at least %3 mm)</source>
        <translation>nicht herstellbar: %1 (%2 mm, mindestens %3 mm nötig)</translation>
    </message>
    <message>
        <source>cannot be made: every part dimension must be a positive number of mm</source>
        <translation>nicht herstellbar: jedes Teilemaß muss eine positive Zahl in mm sein</translation>
    </message>
    <message>
        <source>segments: must be in [8, 1024], got %1</source>
        <translation>segments: muss in [8, 1024] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>the lever (R_A %1 mm) is shorter than its hub (radius %2 mm) plus the anchor hole</source>
        <translation>der Hebel (R_A %1 mm) ist kürzer als seine Nabe (Radius %2 mm) plus das Ankerloch</translation>
    </message>
    <message>
        <source>the anchor hole (Ø%1 mm) breaks out of the arm (width %2 mm): wall</source>
        <translation>das Ankerloch (Ø%1 mm) bricht aus dem Arm (Breite %2 mm) aus: Wand</translation>
    </message>
    <message>
        <source>the horn screw holes (Ø%1 mm on Ø%2 mm) break out of the hub: wall</source>
        <translation>die Horn-Schraubenlöcher (Ø%1 mm auf Ø%2 mm) brechen aus der Nabe aus: Wand</translation>
    </message>
    <message>
        <source>cannot be made: the arm (width %1 mm) is not narrower than the hub (Ø%2 mm)</source>
        <translation>nicht herstellbar: der Arm (Breite %1 mm) ist nicht schmaler als die Nabe (Ø%2 mm)</translation>
    </message>
    <message>
        <source>the pulley guide (R_B %1 mm) is too small around its axle (Ø%2 mm): wall</source>
        <translation>die Seilführung (R_B %1 mm) ist um ihre Achse (Ø%2 mm) zu klein: Wand</translation>
    </message>
    <message>
        <source>cannot be made: the groove (%1 mm high at %2 mm) does not fit the pulley guide (%3 mm high)</source>
        <translation>nicht herstellbar: die Rille (%1 mm hoch bei %2 mm) passt nicht in die Seilführung (%3 mm hoch)</translation>
    </message>
    <message>
        <source>cannot be made: the pulley guide (radius %1 mm at L %2, H %3 mm) overlaps the servo body (x ±%4, y %5…%6 mm) by %7 mm</source>
        <translation>nicht herstellbar: die Seilführung (Radius %1 mm bei L %2, H %3 mm) überlappt das Servogehäuse (x ±%4, y %5…%6 mm) um %7 mm</translation>
    </message>
    <message>
        <source>cannot be made: the lever (R_A %1 mm) is shorter than its hub and fillet (%2 mm)</source>
        <translation>nicht herstellbar: der Hebel (R_A %1 mm) ist kürzer als Nabe und Verrundung (%2 mm)</translation>
    </message>
    <message>
        <source>%1 not found: install the Debian package openscad (apt-get install openscad) to export STL</source>
        <translation>%1 nicht gefunden: für den STL-Export das Debian-Paket openscad installieren (apt-get install openscad)</translation>
    </message>
    <message>
        <source>cannot create a temporary folder for openscad (%1)</source>
        <translation>kann keinen temporären Ordner für openscad anlegen (%1)</translation>
    </message>
    <message>
        <source>%1 could not be started: %2</source>
        <translation>%1 konnte nicht gestartet werden: %2</translation>
    </message>
    <message>
        <source>openscad: cancelled</source>
        <translation>openscad: abgebrochen</translation>
    </message>
    <message>
        <source>openscad: no result after %1 s</source>
        <translation>openscad: kein Ergebnis nach %1 s</translation>
    </message>
    <message>
        <source>openscad failed (exit %1): %2</source>
        <translation>openscad fehlgeschlagen (Exit %1): %2</translation>
    </message>
    <message>
        <source>openscad wrote no STL: %1</source>
        <translation>openscad hat keine STL geschrieben: %1</translation>
    </message>
    <message>
        <source>openscad wrote no ASCII STL</source>
        <translation>openscad hat keine ASCII-STL geschrieben</translation>
    </message>
    <message>
        <source>STL line %1: not a vertex: %2</source>
        <translation>STL-Zeile %1: kein Eckpunkt: %2</translation>
    </message>
    <message>
        <source>STL: %1 vertices is not a whole number of facets</source>
        <translation>STL: %1 Eckpunkte ergeben keine ganze Zahl von Facetten</translation>
    </message>
    <message>
        <source>%1.%2: missing (an integer in [%3, %4] is required)</source>
        <translation>%1.%2: fehlt (eine ganze Zahl in [%3, %4] ist erforderlich)</translation>
    </message>
    <message>
        <source>%1.%2: must be an integer, got %3</source>
        <translation>%1.%2: muss eine ganze Zahl sein, ist aber %3</translation>
    </message>
    <message>
        <source>%1.%2: %3 is outside [%4, %5]</source>
        <translation>%1.%2: %3 liegt außerhalb von [%4, %5]</translation>
    </message>
    <message>
        <source>lerobot: motor name &quot;%1&quot; is used twice</source>
        <translation>lerobot: Motorname „%1“ wird doppelt verwendet</translation>
    </message>
    <message>
        <source>lerobot.%1.homing_offset: %2 is outside [-%3, %3]</source>
        <translation>lerobot.%1.homing_offset: %2 liegt außerhalb von [-%3, %3]</translation>
    </message>
    <message>
        <source>not valid JSON at byte %1: %2</source>
        <translation>kein gültiges JSON bei Byte %1: %2</translation>
    </message>
    <message>
        <source>a LeRobot calibration must be one JSON object keyed by motor name</source>
        <translation>eine LeRobot-Kalibrierung muss ein JSON-Objekt mit Motornamen als Schlüsseln sein</translation>
    </message>
    <message>
        <source>the LeRobot calibration names no motor</source>
        <translation>die LeRobot-Kalibrierung nennt keinen Motor</translation>
    </message>
    <message>
        <source>%1: must be an object {id, drive_mode, homing_offset, range_min, range_max}</source>
        <translation>%1: muss ein Objekt {id, drive_mode, homing_offset, range_min, range_max} sein</translation>
    </message>
    <message>
        <source>%1.range_min: %2 is above range_max %3: the travel crosses the encoder&apos;s 0/4095 wrap (re-home the servo so the travel lies inside 0…4095)</source>
        <translation>%1.range_min: %2 liegt über range_max %3: der Weg überquert den 0/4095-Umbruch des Encoders (Servo neu referenzieren, damit der Weg innerhalb 0…4095 liegt)</translation>
    </message>
    <message>
        <source>%1.id: %2 is used by two motors</source>
        <translation>%1.id: %2 wird von zwei Motoren verwendet</translation>
    </message>
    <message>
        <source>%1.id: %2 matches no motor of the design (ids %3)</source>
        <translation>%1.id: %2 passt zu keinem Motor des Entwurfs (IDs %3)</translation>
    </message>
    <message>
        <source>%1.homing_offset: %2 moves the reference step %3 to %4, outside [0, %5] (across the encoder wrap)</source>
        <translation>%1.homing_offset: %2 verschiebt den Referenzschritt %3 auf %4, außerhalb von [0, %5] (über den Encoder-Umbruch)</translation>
    </message>
    <message>
        <source>motor %1: the stroke %2…%3 rad leaves the soft limits %4…%5 rad</source>
        <translation>Motor %1: der Hub %2…%3 rad verlässt die Software-Grenzen %4…%5 rad</translation>
    </message>
    <message>
        <source>the lever tip is inside the pulley at θ_A0</source>
        <translation>die Hebelspitze liegt bei θ_A0 innerhalb der Umlenkrolle</translation>
    </message>
    <message>
        <source>cos φ0 stays above %1 for θ_A0 in [%2, %3] rad</source>
        <translation>cos φ0 bleibt für θ_A0 in [%2, %3] rad über %1</translation>
    </message>
    <message>
        <source>lever tip inside the pulley over the whole start-angle range θ_A0 ∈ [%1, %2] rad (tip at least %3 m inside the pulley rim, R_B = %4 m): move the pulley or change R_A</source>
        <translation>Hebelspitze im ganzen Startwinkelbereich θ_A0 ∈ [%1, %2] rad in der Rolle (mindestens %3 m innerhalb des Rollenrands, R_B = %4 m): Rolle verschieben oder R_A ändern</translation>
    </message>
    <message>
        <source>The lever tip comes within %1 of the pulley rim during the stroke (needs more than %2).</source>
        <translation>Die Hebelspitze kommt dem Rollenrand während des Hubs auf %1 nahe (nötig: mehr als %2).</translation>
    </message>
    <message>
        <source>The lever tip is %1 inside the pulley at θ_A0 = %2: move the pulley or change R_A.</source>
        <translation>Die Hebelspitze liegt bei θ_A0 = %2 um %1 in der Rolle: Rolle verschieben oder R_A ändern.</translation>
    </message>
    <message>
        <source>The lever tip is %1 from the pulley rim at θ_A0 = %2 (needs more than %3).</source>
        <translation>Die Hebelspitze ist bei θ_A0 = %2 nur %1 vom Rollenrand entfernt (nötig: mehr als %3).</translation>
    </message>
    <message>
        <source>cos φ falls to %1 during the stroke: the pull is not monotone.</source>
        <translation>cos φ fällt während des Hubs auf %1: der Zug ist nicht monoton.</translation>
    </message>
    <message>
        <source>cos φ0 is %1 at θ_A0 = %2: the lever does not pull the tendon from here.</source>
        <translation>cos φ0 ist %1 bei θ_A0 = %2: der Hebel zieht die Sehne von hier aus nicht.</translation>
    </message>
    <message>
        <source>The target pull %1 is out of reach from θ_A0 = %2: at most %3 before cos φ reaches 0, the tip meets the pulley or the stroke exceeds the max stroke %4.</source>
        <translation>Der Soll-Zug %1 ist von θ_A0 = %2 aus nicht erreichbar: höchstens %3, bevor cos φ 0 erreicht, die Spitze die Rolle trifft oder der Hub den maximalen Hub %4 überschreitet.</translation>
    </message>
    <message>
        <source>The exit point leaves θ_B ∈ [%1, %2] during the stroke (θ_B from %3 to %4).</source>
        <translation>Der Austrittspunkt verlässt während des Hubs θ_B ∈ [%1, %2] (θ_B von %3 bis %4).</translation>
    </message>
    <message>
        <source>The stroke is infeasible.</source>
        <translation>Der Hub ist nicht realisierbar.</translation>
    </message>
    <message>
        <source>servo %1 reported %2</source>
        <translation>Servo %1 meldete %2</translation>
    </message>
    <message>
        <source>servo %1: on a noisy bus its reply disagreed with the previous one; not taken</source>
        <translation>Servo %1: auf einem gestörten Bus widersprach die Antwort der vorigen; nicht übernommen</translation>
    </message>
    <message>
        <source>impossible %1 %2</source>
        <translation>unmöglichen Wert %1 %2</translation>
    </message>
    <message>
        <source>%1: the device went away (unplugged, or the simulator stopped): %2</source>
        <translation>%1: das Gerät ist verschwunden (ausgesteckt, oder der Simulator wurde beendet): %2</translation>
    </message>
    <message>
        <source>goal %1 for servo %2 refused: its position offset changed and its calibration no longer fits the encoder range; calibrate it again</source>
        <translation>Ziel %1 für Servo %2 abgelehnt: sein Positions-Offset hat sich geändert und seine Kalibrierung passt nicht mehr in den Encoder-Bereich; bitte neu kalibrieren</translation>
    </message>
    <message>
        <source>torque on for servo %1 refused: what its goal register holds is not known; switch torque on with the safe start (goal := present position)</source>
        <translation>Einschalten des Drehmoments für Servo %1 abgelehnt: der Inhalt seines Zielregisters ist unbekannt; Drehmoment mit dem sicheren Start einschalten (Ziel := aktuelle Position)</translation>
    </message>
    <message>
        <source>torque on for servo %1 refused: its goal register holds %2</source>
        <translation>Einschalten des Drehmoments für Servo %1 abgelehnt: sein Zielregister enthält %2</translation>
    </message>
    <message>
        <source>ACTION refused: the waiting REG_WRITE: %1</source>
        <translation>ACTION abgelehnt: der wartende REG_WRITE: %1</translation>
    </message>
    <message>
        <source>every servo</source>
        <translation>jeden Servo</translation>
    </message>
    <message>
        <source>servo %1</source>
        <translation>Servo %1</translation>
    </message>
    <message>
        <source>operating_mode (33) = %1 for %2 refused: outside position mode (0) goals are no positions and the soft limits of the active calibration would mean nothing</source>
        <translation>operating_mode (33) = %1 für %2 abgelehnt: außerhalb des Positionsmodus (0) sind Ziele keine Positionen, und die Software-Grenzen der aktiven Kalibrierung wären bedeutungslos</translation>
    </message>
    <message>
        <source>%1 (%2) for %3 refused: half the register written while a calibration is active</source>
        <translation>%1 (%2) für %3 abgelehnt: nur die Hälfte des Registers geschrieben, während eine Kalibrierung aktiv ist</translation>
    </message>
    <message>
        <source>%1 (%2) for %3 refused: it changes how encoder steps map to the shaft while a calibration is active</source>
        <translation>%1 (%2) für %3 abgelehnt: es ändert die Zuordnung der Encoder-Schritte zur Welle, während eine Kalibrierung aktiv ist</translation>
    </message>
    <message>
        <source>id (5) for %1 refused as a raw write: the calibration would stay behind; change the ID with Change ID, which carries the calibration along</source>
        <translation>id (5) für %1 als Rohschreibzugriff abgelehnt: die Kalibrierung bliebe zurück; die ID mit „ID ändern“ ändern, das die Kalibrierung mitnimmt</translation>
    </message>
    <message>
        <source>position_offset (31) for %1 refused as a raw write: it moves where goals land; write the register by name (the control table), which shifts the calibration with it</source>
        <translation>position_offset (31) für %1 als Rohschreibzugriff abgelehnt: es verschiebt, wo Ziele landen; das Register über seinen Namen schreiben (Steuertabelle), was die Kalibrierung mitverschiebt</translation>
    </message>
    <message>
        <source>torque_enable (40) = 128 for %1 refused as a raw write: the midpoint calibration moves the offset; use the mid-point calibration, which shifts the calibration with it</source>
        <translation>torque_enable (40) = 128 für %1 als Rohschreibzugriff abgelehnt: die Mittelpunkt-Kalibrierung verschiebt den Offset; die Mittelpunkt-Kalibrierung verwenden, die die Kalibrierung mitverschiebt</translation>
    </message>
    <message>
        <source>%1 (%2) = %3 for servo %4 refused: the servo would clamp goals inside its soft limits %5…%6 to it</source>
        <translation>%1 (%2) = %3 für Servo %4 abgelehnt: der Servo würde Ziele innerhalb seiner Software-Grenzen %5…%6 darauf begrenzen</translation>
    </message>
    <message>
        <source>servo %1: after the offset change its %2 (%3) would clamp goals inside its soft limits %4…%5 to it; refused</source>
        <translation>Servo %1: nach der Offset-Änderung würde sein %2 (%3) Ziele innerhalb seiner Software-Grenzen %4…%5 darauf begrenzen; abgelehnt</translation>
    </message>
    <message>
        <source>servo %1: moving the offset by %2 steps would move its soft limits to %3…%4, outside the encoder range 0…4095; refused (re-centre the travel, then calibrate again)</source>
        <translation>Servo %1: eine Verschiebung des Offsets um %2 Schritte würde seine Software-Grenzen auf %3…%4 verschieben, außerhalb des Encoder-Bereichs 0…4095; abgelehnt (Verfahrweg neu zentrieren, dann neu kalibrieren)</translation>
    </message>
    <message>
        <source>position_offset (31) of servo %1 changed from %2 to %3</source>
        <translation>position_offset (31) von Servo %1 von %2 auf %3 geändert</translation>
    </message>
    <message>
        <source>%1; its calibration no longer holds (%2): goals for it are refused until it is calibrated again</source>
        <translation>%1; seine Kalibrierung gilt nicht mehr (%2): Ziele dafür werden abgelehnt, bis er neu kalibriert ist</translation>
    </message>
    <message>
        <source>%1; its calibration moved with it: soft limits %2…%3, reference step %4</source>
        <translation>%1; seine Kalibrierung wurde mitverschoben: Software-Grenzen %2…%3, Referenzschritt %4</translation>
    </message>
    <message>
        <source>id %1 answered on this bus before and may only be silent now; refused (scan again once it is gone)</source>
        <translation>ID %1 hat an diesem Bus schon geantwortet und schweigt vielleicht nur; abgelehnt (erneut scannen, wenn er entfernt ist)</translation>
    </message>
    <message>
        <source>servo %1 is now ID %2; its calibration (soft limits %3…%4) moved with it</source>
        <translation>Servo %1 hat jetzt die ID %2; seine Kalibrierung (Software-Grenzen %3…%4) wurde mitgenommen</translation>
    </message>
    <message>
        <source>servo %1: midpoint calibration</source>
        <translation>Servo %1: Mittelpunkt-Kalibrierung</translation>
    </message>
    <message>
        <source>the hand&apos;s connection</source>
        <translation>die Verbindung zur Hand</translation>
    </message>
    <message>
        <source>The hand is not connected.</source>
        <translation>Die Hand ist nicht verbunden.</translation>
    </message>
    <message>
        <source>rejected (%1)</source>
        <translation>verworfen (%1)</translation>
    </message>
    <message>
        <source>%1: cannot write the capture (%2)</source>
        <translation>%1: Mitschnitt kann nicht geschrieben werden (%2)</translation>
    </message>
    <message>
        <source>%1: cannot read (%2)</source>
        <translation>%1: kann nicht gelesen werden (%2)</translation>
    </message>
    <message>
        <source>%1: not a bus capture (the first line must be &quot;%2&quot;)</source>
        <translation>%1: kein Bus-Mitschnitt (die erste Zeile muss &quot;%2&quot; lauten)</translation>
    </message>
    <message>
        <source>%1 line %2: %3 fields, expected time_us dir id code verdict rtt_us source and the bytes</source>
        <translation>%1 Zeile %2: %3 Felder, erwartet time_us dir id code verdict rtt_us source und die Bytes</translation>
    </message>
    <message>
        <source>%1 line %2: dir &apos;%3&apos; is neither tx nor rx</source>
        <translation>%1 Zeile %2: dir &apos;%3&apos; ist weder tx noch rx</translation>
    </message>
    <message>
        <source>%1 line %2: byte &apos;%3&apos; is not two hex digits</source>
        <translation>%1 Zeile %2: Byte &apos;%3&apos; sind nicht zwei Hex-Ziffern</translation>
    </message>
    <message>
        <source>line %1 (%2): captured [%3], simulator [%4]</source>
        <translation>Zeile %1 (%2): mitgeschnitten [%3], Simulator [%4]</translation>
    </message>
    <message>
        <source>trial %1: no intact position sample</source>
        <translation>Versuch %1: kein intakter Positionswert</translation>
    </message>
    <message>
        <source>no trial: no flexion command followed by an extension command</source>
        <translation>kein Versuch: kein Beugebefehl, auf den ein Streckbefehl folgt</translation>
    </message>
    <message>
        <source>id: servo %1 is not in the log (it has %2)</source>
        <translation>id: Servo %1 ist nicht im Log (es enthält %2)</translation>
    </message>
    <message>
        <source>the log&apos;s goals for servo %1 go to %2 different steps (%3), not 2: give the flexion and extension steps</source>
        <translation>die Ziele des Logs für Servo %1 gehen zu %2 verschiedenen Schritten (%3), nicht 2: Beuge- und Streckschritt angeben</translation>
    </message>
    <message>
        <source>no trial: the log has no goal of servo %1 to step %2 followed by one to step %3</source>
        <translation>kein Versuch: das Log hat kein Ziel von Servo %1 auf Schritt %2, gefolgt von einem auf Schritt %3</translation>
    </message>
    <message>
        <source>rate_hz: the header gives no sample rate (&apos;%1&apos;)</source>
        <translation>rate_hz: der Kopf nennt keine Abtastrate (‚%1‘)</translation>
    </message>
    <message>
        <source>window: need 0 ≤ before, 0 &lt; after and before + after ≤ 3600 s, got %1 and %2</source>
        <translation>window: erforderlich sind 0 ≤ davor, 0 &lt; danach und davor + danach ≤ 3600 s, erhalten %1 und %2</translation>
    </message>
    <message>
        <source>grid: must be &gt; 0 s with at most 100000 points, got %1</source>
        <translation>grid: muss &gt; 0 s sein, mit höchstens 100000 Punkten, erhalten %1</translation>
    </message>
    <message>
        <source>%1: no column &apos;%2&apos;</source>
        <translation>%1: keine Spalte ‚%2‘</translation>
    </message>
    <message>
        <source>no event &apos;%1&apos; in the recordings</source>
        <translation>kein Ereignis ‚%1‘ in den Aufzeichnungen</translation>
    </message>
    <message>
        <source>%1: not valid JSON at offset %2: %3</source>
        <translation>%1: kein gültiges JSON bei Offset %2: %3</translation>
    </message>
    <message>
        <source>%1: the file must hold one JSON object</source>
        <translation>%1: die Datei muss genau ein JSON-Objekt enthalten</translation>
    </message>
    <message>
        <source>%1: format: expected &quot;%2&quot;, got &quot;%3&quot;</source>
        <translation>%1: format: „%2“ erwartet, aber „%3“ erhalten</translation>
    </message>
    <message>
        <source>%1: version: this build reads version %2, got %3</source>
        <translation>%1: version: diese Version liest Version %2, erhalten %3</translation>
    </message>
    <message>
        <source>%1: annotations: must be an array</source>
        <translation>%1: annotations: muss ein Array sein</translation>
    </message>
    <message>
        <source>%1: annotations[%2].time_s: must be a finite number</source>
        <translation>%1: annotations[%2].time_s: muss eine endliche Zahl sein</translation>
    </message>
    <message>
        <source>%1: annotations[%2].text: must be a non-empty string</source>
        <translation>%1: annotations[%2].text: muss eine nicht leere Zeichenkette sein</translation>
    </message>
    <message>
        <source>%1: annotations[%2].text: %3 characters, at most %4</source>
        <translation>%1: annotations[%2].text: %3 Zeichen, höchstens %4</translation>
    </message>
    <message>
        <source>%1: no &apos;%2&apos; table</source>
        <translation>%1: keine Tabelle ‚%2‘</translation>
    </message>
    <message>
        <source>missing column &apos;%1&apos;</source>
        <translation>Spalte ‚%1‘ fehlt</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is neither a trial number nor mean/std</source>
        <translation>‚%1‘ ist weder eine Versuchsnummer noch mean/std</translation>
    </message>
    <message>
        <source>time does not increase</source>
        <translation>die Zeit nimmt nicht zu</translation>
    </message>
    <message>
        <source>%1: the speed test has no band rows</source>
        <translation>%1: der Geschwindigkeitstest hat keine Bandzeilen</translation>
    </message>
    <message>
        <source>an empty line inside the latency log</source>
        <translation>eine leere Zeile im Latenzprotokoll</translation>
    </message>
    <message>
        <source>column received_s: &apos;%1&apos; is not a number</source>
        <translation>Spalte received_s: ‚%1‘ ist keine Zahl</translation>
    </message>
    <message>
        <source>%1: the latency log has no throws</source>
        <translation>%1: das Latenzprotokoll enthält keine Würfe</translation>
    </message>
    <message>
        <source>%1.id: %2 takes the name of motor %3, which the file does not name (LeRobot names each motor once)</source>
        <translation>%1.id: %2 übernimmt den Namen von Motor %3, den die Datei nicht nennt (LeRobot vergibt jeden Motornamen nur einmal)</translation>
    </message>
    <message>
        <source>%1 line %2: time_us %3 is before the previous request&apos;s</source>
        <translation>%1 Zeile %2: time_us %3 liegt vor dem der vorigen Anfrage</translation>
    </message>
    <message>
        <source>%1 line %2: time_us %3 is %4 s after the first request, more than the %5 s a replay covers</source>
        <translation>%1 Zeile %2: time_us %3 liegt %4 s nach der ersten Anfrage, mehr als die %5 s, die eine Wiedergabe abdeckt</translation>
    </message>
    <message>
        <source>%1 line %2: field %3 is empty (the fields are separated by one space)</source>
        <translation>%1 Zeile %2: Feld %3 ist leer (die Felder sind durch genau ein Leerzeichen getrennt)</translation>
    </message>
    <message>
        <source>%1 line %2: time_us &apos;%3&apos; is not a time in µs from 0 to %4</source>
        <translation>%1 Zeile %2: time_us &apos;%3&apos; ist keine Zeit in µs von 0 bis %4</translation>
    </message>
    <message>
        <source>%1 line %2: id &apos;%3&apos; is neither &apos;-&apos; nor 0…255</source>
        <translation>%1 Zeile %2: id &apos;%3&apos; ist weder &apos;-&apos; noch 0…255</translation>
    </message>
    <message>
        <source>%1 line %2: code &apos;%3&apos; is neither &apos;-&apos; nor 0…255</source>
        <translation>%1 Zeile %2: code &apos;%3&apos; ist weder &apos;-&apos; noch 0…255</translation>
    </message>
    <message>
        <source>%1 line %2: rtt_us &apos;%3&apos; is neither &apos;-&apos; nor a time in µs from 0 to %4</source>
        <translation>%1 Zeile %2: rtt_us &apos;%3&apos; ist weder &apos;-&apos; noch eine Zeit in µs von 0 bis %4</translation>
    </message>
    <message>
        <source>%1: missing</source>
        <translation>%1: fehlt</translation>
    </message>
    <message>
        <source>%1: %2 outside %3…%4</source>
        <translation>%1: %2 außerhalb von %3…%4</translation>
    </message>
    <message>
        <source>%1: expected %2, got %3</source>
        <translation>%1: %2 erwartet, aber %3 erhalten</translation>
    </message>
    <message>
        <source>an integer</source>
        <translation>eine ganze Zahl</translation>
    </message>
    <message>
        <source>an object</source>
        <translation>ein Objekt</translation>
    </message>
    <message>
        <source>&quot;MAJOR.MINOR&quot; with each 0…255</source>
        <translation>„MAJOR.MINOR“ mit je 0…255</translation>
    </message>
    <message>
        <source>an array</source>
        <translation>ein Array</translation>
    </message>
    <message>
        <source>%1.address: %2 is no register of the control table</source>
        <translation>%1.address: %2 ist kein Register der Steuertabelle</translation>
    </message>
    <message>
        <source>%1: %2 (%3) appears twice</source>
        <translation>%1: %2 (%3) kommt doppelt vor</translation>
    </message>
    <message>
        <source>%1 (register id)</source>
        <translation>%1 (Register id)</translation>
    </message>
    <message>
        <source>%1 (registers model_low, model_high)</source>
        <translation>%1 (Register model_low, model_high)</translation>
    </message>
    <message>
        <source>%1 (registers firmware_major, firmware_minor)</source>
        <translation>%1 (Register firmware_major, firmware_minor)</translation>
    </message>
    <message>
        <source>%1 (%2): missing</source>
        <translation>%1 (%2): fehlt</translation>
    </message>
    <message>
        <source>not JSON: %1 at byte %2</source>
        <translation>kein JSON: %1 bei Byte %2</translation>
    </message>
    <message>
        <source>version: %1, this program reads version %2</source>
        <translation>version: %1, dieses Programm liest Version %2</translation>
    </message>
    <message>
        <source>a UTC date &quot;YYYY-MM-DDThh:mm:ssZ&quot;</source>
        <translation>ein UTC-Datum „YYYY-MM-DDThh:mm:ssZ“</translation>
    </message>
    <message>
        <source>a string</source>
        <translation>eine Zeichenkette</translation>
    </message>
    <message>
        <source>servos: empty, a backup holds at least one servo</source>
        <translation>servos: leer, eine Sicherung enthält mindestens ein Servo</translation>
    </message>
    <message>
        <source>%1.id: %2 appears twice</source>
        <translation>%1.id: %2 kommt doppelt vor</translation>
    </message>
    <message>
        <source>servo %1: reading registers %2…%3 failed: %4</source>
        <translation>Servo %1: Lesen der Register %2…%3 fehlgeschlagen: %4</translation>
    </message>
    <message>
        <source>servo %1: answers at ID %1 but its id register holds %2</source>
        <translation>Servo %1: antwortet unter ID %1, aber sein id-Register enthält %2</translation>
    </message>
    <message>
        <source>no servo to back up: none answered</source>
        <translation>kein Servo zu sichern: keines hat geantwortet</translation>
    </message>
    <message>
        <source>servo %1 does not answer: %2</source>
        <translation>Servo %1 antwortet nicht: %2</translation>
    </message>
    <message>
        <source>servo %1: not in the backup</source>
        <translation>Servo %1: nicht in der Sicherung</translation>
    </message>
    <message>
        <source>register &quot;%1&quot;: not in the control table</source>
        <translation>Register „%1“: nicht in der Steuertabelle</translation>
    </message>
    <message>
        <source>%1 (%2): read-only, it cannot be restored</source>
        <translation>%1 (%2): nur lesbar, kann nicht wiederhergestellt werden</translation>
    </message>
    <message>
        <source>%1 (%2): not restored; torque, goals and the EEPROM lock are the servo&apos;s state, not its configuration</source>
        <translation>%1 (%2): wird nicht wiederhergestellt; Drehmoment, Ziele und die EEPROM-Sperre sind der Zustand des Servos, nicht seine Konfiguration</translation>
    </message>
    <message>
        <source>servo %1: live ID %2 outside 0…%3</source>
        <translation>Servo %1: aktuelle ID %2 außerhalb von 0…%3</translation>
    </message>
    <message>
        <source>servo %1: live ID %2 is given to two servos of the backup</source>
        <translation>Servo %1: aktuelle ID %2 ist zwei Servos der Sicherung zugeordnet</translation>
    </message>
    <message>
        <source>link baud rate %1: not a Feetech rate</source>
        <translation>Baudrate der Verbindung %1: keine Feetech-Rate</translation>
    </message>
    <message>
        <source>EEPROM locked</source>
        <translation>EEPROM gesperrt</translation>
    </message>
    <message>
        <source>EEPROM lock NOT confirmed on servo %1</source>
        <translation>EEPROM-Sperre an Servo %1 NICHT bestätigt</translation>
    </message>
    <message>
        <source>nothing written</source>
        <translation>nichts geschrieben</translation>
    </message>
    <message>
        <source>written: %1</source>
        <translation>geschrieben: %1</translation>
    </message>
    <message>
        <source>Registers restored: %1 (%2 already held their value); %3; link at %4 baud</source>
        <translation>Register wiederhergestellt: %1 (%2 hatten ihren Wert bereits); %3; Verbindung bei %4 Baud</translation>
    </message>
    <message>
        <source>Restore stopped: %1; %2; link at %3 baud</source>
        <translation>Wiederherstellung abgebrochen: %1; %2; Verbindung bei %3 Baud</translation>
    </message>
    <message>
        <source>servo %1 (the backup&apos;s servo %2) at %3 baud: %4</source>
        <translation>Servo %1 (Servo %2 der Sicherung) bei %3 Baud: %4</translation>
    </message>
    <message>
        <source>servo %1 is model %2, the backup&apos;s servo %3 is model %4; not restored</source>
        <translation>Servo %1 ist Modell %2, Servo %3 der Sicherung ist Modell %4; nicht wiederhergestellt</translation>
    </message>
    <message>
        <source>servo %1: torque off before the restore failed: %2</source>
        <translation>Servo %1: Abschalten des Drehmoments vor der Wiederherstellung fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>servo %1: %2 (%3) = %4 not restored: %5</source>
        <translation>Servo %1: %2 (%3) = %4 nicht wiederhergestellt: %5</translation>
    </message>
    <message>
        <source>servo %1: id (5) = %2 not restored: %3</source>
        <translation>Servo %1: id (5) = %2 nicht wiederhergestellt: %3</translation>
    </message>
    <message>
        <source>servo %1: baud_rate (6) = %2 not restored: %3</source>
        <translation>Servo %1: baud_rate (6) = %2 nicht wiederhergestellt: %3</translation>
    </message>
    <message>
        <source>%1: not in the log</source>
        <translation>%1: nicht im Log</translation>
    </message>
    <message>
        <source>id: servo %1 is not in the log</source>
        <translation>id: Servo %1 ist nicht im Log</translation>
    </message>
    <message>
        <source>the measured extension θ_A %1 rad puts the lever tip inside the design&apos;s pulley</source>
        <translation>die gemessene Streckung θ_A %1 rad legt die Hebelspitze in die Umlenkrolle des Entwurfs</translation>
    </message>
    <message>
        <source>%1: %2 samples with an intact lever angle, at least %3 needed</source>
        <translation>%1: %2 Messwerte mit intaktem Hebelwinkel, mindestens %3 nötig</translation>
    </message>
    <message>
        <source>id %1: the lever never moved while %2 was logged</source>
        <translation>id %1: der Hebel hat sich nie bewegt, während %2 aufgezeichnet wurde</translation>
    </message>
    <message>
        <source>%1: the fitted reading stays at %2 mV over the whole pull</source>
        <translation>%1: der angepasste Messwert bleibt über den ganzen Zug bei %2 mV</translation>
    </message>
    <message>
        <source>%1: %2 %3 is outside %4…%5 %3</source>
        <translation>%1: %2 %3 liegt außerhalb von %4…%5 %3</translation>
    </message>
    <message>
        <source>min-voltage: %1 V must be below max-voltage %2 V</source>
        <translation>min-voltage: %1 V muss unter max-voltage %2 V liegen</translation>
    </message>
    <message>
        <source>servo %1: %2; protection switched its torque off (acknowledge the alarm, then switch torque on)</source>
        <translation>Servo %1: %2; der Schutz hat sein Drehmoment abgeschaltet (Alarm quittieren, dann Drehmoment einschalten)</translation>
    </message>
    <message>
        <source>servo %1: %2; protection limited its torque to %3 % (acknowledge the alarm to restore it)</source>
        <translation>Servo %1: %2; der Schutz hat sein Drehmoment auf %3 % begrenzt (Alarm quittieren, um es wiederherzustellen)</translation>
    </message>
    <message>
        <source>servo %1: no intact reply for %2 s (gone from the bus? check its cable and power)</source>
        <translation>Servo %1: seit %2 s keine intakte Antwort (nicht mehr am Bus? Kabel und Stromversorgung prüfen)</translation>
    </message>
    <message>
        <source>no intact reply for %1 s</source>
        <translation>seit %1 s keine intakte Antwort</translation>
    </message>
    <message>
        <source>servo %1 reports status 0x%2: %3</source>
        <translation>Servo %1 meldet Status 0x%2: %3</translation>
    </message>
    <message>
        <source>servo %1: temperature %2 °C, at or above the alarm threshold %3 °C</source>
        <translation>Servo %1: Temperatur %2 °C, auf oder über der Alarmschwelle %3 °C</translation>
    </message>
    <message>
        <source>servo %1: supply %2 V, outside %3…%4 V</source>
        <translation>Servo %1: Versorgung %2 V, außerhalb von %3…%4 V</translation>
    </message>
    <message>
        <source>temperature %1 °C reached the protection limit %2 °C</source>
        <translation>Temperatur %1 °C hat die Schutzgrenze %2 °C erreicht</translation>
    </message>
    <message>
        <source>servo %1: pushing at stall (load %2 %) for %3 s</source>
        <translation>Servo %1: drückt seit %3 s blockiert (Last %2 %)</translation>
    </message>
    <message>
        <source>stalled for %1 s (limit %2 s)</source>
        <translation>seit %1 s blockiert (Grenze %2 s)</translation>
    </message>
    <message>
        <source>Servo %1 pushed at stall without moving: it now holds step %2, a little back from where it lies, with the torque that takes instead of pressing on and heating up.</source>
        <translation>Servo %1 drückte blockiert, ohne sich zu bewegen: Er hält jetzt Schritt %2, ein wenig zurück von seiner Lage, mit dem dafür nötigen Drehmoment, statt weiter zu drücken und heiß zu werden.</translation>
    </message>
    <message>
        <source>servo %1: protection acknowledged; torque limit back to %2 %</source>
        <translation>Servo %1: Schutz quittiert; Drehmomentgrenze wieder %2 %</translation>
    </message>
    <message>
        <source>%1 — but it could not be sent: %2</source>
        <translation>%1 — konnte aber nicht gesendet werden: %2</translation>
    </message>
    <message>
        <source>%1: must be an object, got %2</source>
        <translation>%1: muss ein Objekt sein, ist aber %2</translation>
    </message>
    <message>
        <source>load.fingers: must be an array, got %1</source>
        <translation>load.fingers: muss ein Array sein, ist aber %1</translation>
    </message>
    <message>
        <source>load.fingers: at most %1 fingers, got %2</source>
        <translation>load.fingers: höchstens %1 Finger, erhalten %2</translation>
    </message>
    <message>
        <source>load.fingers[%1]: must be an object, got %2</source>
        <translation>load.fingers[%1]: muss ein Objekt sein, ist aber %2</translation>
    </message>
    <message>
        <source>%1 must be in [0, %2], got %3</source>
        <translation>%1 muss in [0, %2] liegen, ist aber %3</translation>
    </message>
    <message>
        <source>the stroke itself is infeasible: %1</source>
        <translation>der Hub selbst ist nicht realisierbar: %1</translation>
    </message>
    <message>
        <source>the servo stalls at Δθ_A = %1 rad of %2 (%3 of %4 mm pulled): the fingers need more torque than it has</source>
        <translation>der Servo bleibt bei Δθ_A = %1 rad von %2 stehen (%3 von %4 mm gezogen): die Finger brauchen mehr Drehmoment, als er hat</translation>
    </message>
    <message>
        <source>the servo cannot hold the fingers at Δθ_A = %1 rad: force margin %2 &lt; 1</source>
        <translation>der Servo kann die Finger bei Δθ_A = %1 rad nicht halten: Kraftreserve %2 &lt; 1</translation>
    </message>
    <message>
        <source>servo %1: voltage must be in [%2, %3] V, got %4</source>
        <translation>Servo %1: Spannung muss in [%2, %3] V liegen, ist aber %4</translation>
    </message>
    <message>
        <source>servo model must be one of %1, got &quot;%2&quot;</source>
        <translation>Servomodell muss eines von %1 sein, ist aber „%2“</translation>
    </message>
    <message>
        <source>ΔL = %1 m is not below 2·R_A = %2 m: no lever stroke pulls that far</source>
        <translation>ΔL = %1 m liegt nicht unter 2·R_A = %2 m: kein Hebelhub zieht so weit</translation>
    </message>
    <message>
        <source>R_A = %1 m reaches past the pulley (|O_B| − R_B = %2 m): the closed form does not cover it</source>
        <translation>R_A = %1 m reicht über die Rolle hinaus (|O_B| − R_B = %2 m): die geschlossene Form gilt hier nicht</translation>
    </message>
    <message>
        <source>Δθ_A* = %1 rad exceeds max_stroke = %2 rad</source>
        <translation>Δθ_A* = %1 rad überschreitet max_stroke = %2 rad</translation>
    </message>
    <message>
        <source>θ_A0* = %1 rad lies outside [θ_min, θ_max] = [%2, %3] rad: the optimum is on %4</source>
        <translation>θ_A0* = %1 rad liegt außerhalb von [θ_min, θ_max] = [%2, %3] rad: das Optimum liegt auf %4</translation>
    </message>
    <message>
        <source>the exit point of the tangent configuration, θ_B* = %1 rad, lies outside [−π/2, 0]</source>
        <translation>der Austrittspunkt der Tangentenlage, θ_B* = %1 rad, liegt außerhalb von [−π/2, 0]</translation>
    </message>
    <message>
        <source>at the tangent configuration the tip comes within %1 m of the pulley rim (min_clearance %2 m)</source>
        <translation>in der Tangentenlage kommt die Hebelspitze bis auf %1 m an den Rollenrand heran (min_clearance %2 m)</translation>
    </message>
    <message>
        <source>the stroke from θ_A0* = %1 rad is infeasible: %2</source>
        <translation>der Hub ab θ_A0* = %1 rad ist nicht realisierbar: %2</translation>
    </message>
    <message>
        <source>the exact stroke from θ_A0* = %1 rad differs from the closed form by %2</source>
        <translation>der exakte Hub ab θ_A0* = %1 rad weicht um %2 von der geschlossenen Form ab</translation>
    </message>
    <message>
        <source>%1 range: need finite lower &lt; upper, got %2:%3 m</source>
        <translation>%1-Bereich: endliche Untergrenze &lt; Obergrenze nötig, erhalten: %2:%3 m</translation>
    </message>
    <message>
        <source>%1 range: %2 must stay &gt; 0 m, got lower %3 m</source>
        <translation>%1-Bereich: %2 muss &gt; 0 m bleiben, Untergrenze ist %3 m</translation>
    </message>
    <message>
        <source>%1 range: must stay within ±%2 m, got %3:%4 m</source>
        <translation>%1-Bereich: muss innerhalb ±%2 m bleiben, erhalten: %3:%4 m</translation>
    </message>
    <message>
        <source>%1 size: must be in [2, %2] cells, got %3</source>
        <translation>%1-Größe: muss in [2, %2] Zellen liegen, erhalten: %3</translation>
    </message>
    <message>
        <source>y: must be another variable than x, both are %1</source>
        <translation>y: muss eine andere Variable als x sein, beide sind %1</translation>
    </message>
    <message>
        <source>candidates: must be in [%1, %2], got %3</source>
        <translation>candidates: muss in [%1, %2] liegen, erhalten: %3</translation>
    </message>
    <message>
        <source>threads: must be in [0, %1] (0: all cores), got %2</source>
        <translation>threads: muss in [0, %1] liegen (0: alle Kerne), erhalten: %2</translation>
    </message>
    <message>
        <source>objective: unknown value %1 (one of %2)</source>
        <translation>objective: unbekannter Wert %1 (erlaubt: %2)</translation>
    </message>
    <message>
        <source>min_force_margin: must be a number or −∞ (none), got %1</source>
        <translation>min_force_margin: muss eine Zahl oder −∞ (keine) sein, ist aber %1</translation>
    </message>
    <message>
        <source>points: must be in [2, 200], got %1</source>
        <translation>points: muss in [2, 200] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>cancelled after %1 runs, %2 points</source>
        <translation>nach %1 Läufen abgebrochen, %2 Punkte</translation>
    </message>
    <message>
        <source>no design within the bounds closes the finger under the constraints</source>
        <translation>kein Entwurf innerhalb der Grenzen schließt den Finger unter den Nebenbedingungen</translation>
    </message>
    <message>
        <source>the force-margin optimum does not close the finger</source>
        <translation>das Optimum der Kraftreserve schließt den Finger nicht</translation>
    </message>
    <message>
        <source>%1 points from %2 runs (%3 evaluations)</source>
        <translation>%1 Punkte aus %2 Läufen (%3 Auswertungen)</translation>
    </message>
    <message>
        <source>tolerance: must be in (0, %1] mm, got %2 mm</source>
        <translation>tolerance: muss in (0, %1] mm liegen, erhalten: %2 mm</translation>
    </message>
    <message>
        <source>samples: must be in [1, %1], got %2</source>
        <translation>samples: muss in [1, %1] liegen, erhalten: %2</translation>
    </message>
    <message>
        <source>band_points: must be 0 or in [2, %1], got %2</source>
        <translation>band_points: muss 0 sein oder in [2, %1] liegen, erhalten: %2</translation>
    </message>
    <message>
        <source>theta_a0: must be a finite angle, got %1</source>
        <translation>theta_a0: muss ein endlicher Winkel sein, erhalten: %1</translation>
    </message>
    <message>
        <source>design: no feasible stroke to hold the tolerances against (%1)</source>
        <translation>design: kein machbarer Hub, gegen den die Toleranzen gerechnet werden können (%1)</translation>
    </message>
    <message>
        <source>theta_a0: the nominal stroke from %1 rad is infeasible (%2)</source>
        <translation>theta_a0: der Nennhub ab %1 rad ist nicht machbar (%2)</translation>
    </message>
    <message>
        <source>Optimum: Δθ_A* = 2·asin(ΔL/2R_A) = %1</source>
        <translation>Optimum: Δθ_A* = 2·asin(ΔL/2R_A) = %1</translation>
    </message>
    <message>
        <source>cos φ* %1 at both ends: depends on R_A only</source>
        <translation>cos φ* %1 an beiden Enden: hängt nur von R_A ab</translation>
    </message>
    <message>
        <source>Optimum on a bound: start-angle range</source>
        <translation>Optimum auf einer Grenze: Startwinkelbereich</translation>
    </message>
    <message>
        <source>θ_A0* %1 is below θ_min %2</source>
        <translation>θ_A0* %1 liegt unter θ_min %2</translation>
    </message>
    <message>
        <source>θ_A0* %1 is above θ_max %2</source>
        <translation>θ_A0* %1 liegt über θ_max %2</translation>
    </message>
    <message>
        <source>Optimum on a bound: exit point θ_B</source>
        <translation>Optimum auf einer Grenze: Austrittspunkt θ_B</translation>
    </message>
    <message>
        <source>θ_B* %1 is outside %2 … %3</source>
        <translation>θ_B* %1 liegt außerhalb %2 … %3</translation>
    </message>
    <message>
        <source>θ_B leaves %1 … %2 during the stroke</source>
        <translation>θ_B verlässt %1 … %2 während des Hubs</translation>
    </message>
    <message>
        <source>Optimum on a bound: clearance</source>
        <translation>Optimum auf einer Grenze: Abstand</translation>
    </message>
    <message>
        <source>tip %1 from the rim, needs more than %2</source>
        <translation>Spitze %1 vom Rand, nötig mehr als %2</translation>
    </message>
    <message>
        <source>Optimum on a bound: max stroke</source>
        <translation>Optimum auf einer Grenze: max. Hub</translation>
    </message>
    <message>
        <source>Δθ_A* %1 exceeds %2</source>
        <translation>Δθ_A* %1 überschreitet %2</translation>
    </message>
    <message>
        <source>No optimum: ΔL is not below 2·R_A</source>
        <translation>Kein Optimum: ΔL liegt nicht unter 2·R_A</translation>
    </message>
    <message>
        <source>ΔL %1, 2·R_A %2</source>
        <translation>ΔL %1, 2·R_A %2</translation>
    </message>
    <message>
        <source>No closed form: the lever reaches</source>
        <translation>Keine geschlossene Form: der Hebel reicht</translation>
    </message>
    <message>
        <source>past the pulley; the sweep&apos;s optimum stands</source>
        <translation>über die Rolle hinaus; das Optimum des Sweeps gilt</translation>
    </message>
    <message>
        <source>No closed-form optimum</source>
        <translation>Kein Optimum in geschlossener Form</translation>
    </message>
    <message>
        <source>for this design (see the stroke)</source>
        <translation>für diesen Entwurf (siehe Hub)</translation>
    </message>
    <message>
        <source>a dextra-design parameter set</source>
        <translation>einen dextra-design-Parametersatz</translation>
    </message>
    <message>
        <source>a design file</source>
        <translation>eine Entwurfsdatei</translation>
    </message>
    <message>
        <source>%1: %2 bytes is too large for %3 (limit %4)</source>
        <translation>%1: %2 Bytes sind zu groß für %3 (Grenze %4)</translation>
    </message>
    <message>
        <source>the file must hold one JSON object (%1)</source>
        <translation>die Datei muss genau ein JSON-Objekt enthalten (%1)</translation>
    </message>
    <message>
        <source>theta_a0: must be finite</source>
        <translation>theta_a0: muss endlich sein</translation>
    </message>
    <message>
        <source>no feasible start angle: %1</source>
        <translation>kein machbarer Startwinkel: %1</translation>
    </message>
    <message>
        <source>an annotations file</source>
        <translation>eine Anmerkungsdatei</translation>
    </message>
    <message>
        <source>the capture is not open</source>
        <translation>der Mitschnitt ist nicht geöffnet</translation>
    </message>
    <message>
        <source>%1: not a Play latency log</source>
        <translation>%1: kein Play-Latenzprotokoll</translation>
    </message>
    <message>
        <source>%1: not a speed test table</source>
        <translation>%1: keine Geschwindigkeitstest-Tabelle</translation>
    </message>
    <message>
        <source>%1: cannot write the latency log (%2)</source>
        <translation>%1: Latenzprotokoll kann nicht geschrieben werden (%2)</translation>
    </message>
    <message>
        <source>latency log: not open</source>
        <translation>Latenzprotokoll: nicht geöffnet</translation>
    </message>
    <message>
        <source>a servo backup</source>
        <translation>eine Servo-Sicherung</translation>
    </message>
</context>
<context>
    <name>dextra::AboutDialog</name>
    <message>
        <source>About Dextra Studio</source>
        <translation>Über Dextra Studio</translation>
    </message>
    <message>
        <source>&lt;h2&gt;Dextra Studio %1&lt;/h2&gt;&lt;p&gt;Design, control and play with the Dextra tendon-driven robotic hand. The kinematics and the simulation-optimisation framework follow the Dextra paper (IEEE RO-MAN 2024, Sec. III-B).&lt;/p&gt;&lt;p&gt;Dextra Studio is free software under the GNU General Public License, version 3 or later.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Dextra Studio %1&lt;/h2&gt;&lt;p&gt;Die sehnengetriebene Roboterhand Dextra entwerfen, steuern und mit ihr spielen. Kinematik und Simulations-Optimierungs-Verfahren folgen dem Dextra-Paper (IEEE RO-MAN 2024, Abschn. III-B).&lt;/p&gt;&lt;p&gt;Dextra Studio ist freie Software unter der GNU General Public License, Version 3 oder später.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Libraries</source>
        <translation>Bibliotheken</translation>
    </message>
    <message>
        <source>built with</source>
        <translation>gebaut mit</translation>
    </message>
    <message>
        <source>GNU LGPL 3.0</source>
        <translation>GNU LGPL 3.0</translation>
    </message>
    <message>
        <source>Mozilla Public License 2.0</source>
        <translation>Mozilla Public License 2.0</translation>
    </message>
    <message>
        <source>GNU LGPL 2.1 or later (parts MIT)</source>
        <translation>GNU LGPL 2.1 oder später (Teile MIT)</translation>
    </message>
    <message>
        <source>GNU GPL 2.0 or later</source>
        <translation>GNU GPL 2.0 oder später</translation>
    </message>
</context>
<context>
    <name>dextra::AnalysisPlots</name>
    <message>
        <source>cos φ threshold line of the Fig. 5 plot</source>
        <translation>cos-φ-Schwellenlinie des Diagramms aus Abb. 5</translation>
    </message>
    <message>
        <source>Pulling efficiency along the stroke (Fig. 5)</source>
        <translation>Wirkungsgrad entlang des Hubs (Abb. 5)</translation>
    </message>
    <message>
        <source>candidates (θ_A0 ↑ blue → orange)</source>
        <translation>Kandidaten (θ_A0 ↑ blau → orange)</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <source>current</source>
        <translation>aktuell</translation>
    </message>
    <message>
        <source>optimum</source>
        <translation>Optimum</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>Schwelle</translation>
    </message>
    <message>
        <source>Cost J over the start angle</source>
        <translation>Kosten J über dem Startwinkel</translation>
    </message>
    <message>
        <source>J</source>
        <translation>J</translation>
    </message>
    <message>
        <source>Stroke Δθ_A over the start angle</source>
        <translation>Hub Δθ_A über dem Startwinkel</translation>
    </message>
    <message>
        <source>Δθ_A</source>
        <translation>Δθ_A</translation>
    </message>
    <message>
        <source>Threshold cos φ</source>
        <translation>Schwelle cos φ</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>rad</translation>
    </message>
    <message>
        <source>Δθ_A from the start (%1)</source>
        <translation>Δθ_A ab Start (%1)</translation>
    </message>
    <message>
        <source>cos φ</source>
        <translation>cos φ</translation>
    </message>
    <message>
        <source>θ_A0 (%1)</source>
        <translation>θ_A0 (%1)</translation>
    </message>
    <message>
        <source>Δθ_A (%1)</source>
        <translation>Δθ_A (%1)</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <source>No feasible start angle: %1</source>
        <translation>Kein machbarer Startwinkel: %1</translation>
    </message>
    <message>
        <source>Nothing to plot. %1</source>
        <translation>Nichts darzustellen. %1</translation>
    </message>
    <message>
        <source>printing tolerance, min – max</source>
        <translation>Drucktoleranz, Min – Max</translation>
    </message>
    <message>
        <source>printing tolerance, 5–95 %</source>
        <translation>Drucktoleranz, 5–95 %</translation>
    </message>
</context>
<context>
    <name>dextra::BackgroundJobBase</name>
    <message>
        <source>an unexpected error ended the background task</source>
        <translation>ein unerwarteter Fehler hat die Hintergrundaufgabe beendet</translation>
    </message>
</context>
<context>
    <name>dextra::BackupPanel</name>
    <message>
        <source>Back up…</source>
        <translation>Sichern…</translation>
    </message>
    <message>
        <source>Save every register of every servo found (IDs 0…%1) to a file</source>
        <translation>Jedes Register jedes gefundenen Servos (IDs 0…%1) in eine Datei speichern</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Öffnen…</translation>
    </message>
    <message>
        <source>Compare with the servos</source>
        <translation>Mit den Servos vergleichen</translation>
    </message>
    <message>
        <source>Compare with a file…</source>
        <translation>Mit einer Datei vergleichen…</translation>
    </message>
    <message>
        <source>Restore selected…</source>
        <translation>Auswahl wiederherstellen…</translation>
    </message>
    <message>
        <source>Write the ticked registers of the backup to the servos: torque off, then per register unlock, write, lock and read back; ID and baud changes last</source>
        <translation>Die angehakten Register der Sicherung auf die Servos schreiben: Drehmoment aus, dann je Register entsperren, schreiben, sperren und zurücklesen; ID- und Baudänderungen zuletzt</translation>
    </message>
    <message>
        <source>No backup loaded.</source>
        <translation>Keine Sicherung geladen.</translation>
    </message>
    <message>
        <source>servo</source>
        <translation>Servo</translation>
    </message>
    <message>
        <source>register</source>
        <translation>Register</translation>
    </message>
    <message>
        <source>address</source>
        <translation>Adresse</translation>
    </message>
    <message>
        <source>area</source>
        <translation>Bereich</translation>
    </message>
    <message>
        <source>backup</source>
        <translation>Sicherung</translation>
    </message>
    <message>
        <source>compared</source>
        <translation>verglichen</translation>
    </message>
    <message>
        <source>Backup %1: %2, servos %3</source>
        <translation>Sicherung %1: %2, Servos %3</translation>
    </message>
    <message>
        <source>Back up the servos</source>
        <translation>Servos sichern</translation>
    </message>
    <message>
        <source>Servo backups (*.json)</source>
        <translation>Servo-Sicherungen (*.json)</translation>
    </message>
    <message>
        <source>Reading every register…</source>
        <translation>Lese jedes Register…</translation>
    </message>
    <message>
        <source>Backup failed: %1</source>
        <translation>Sicherung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Backed up servos %1 to %2.</source>
        <translation>Servos %1 in %2 gesichert.</translation>
    </message>
    <message>
        <source>Open a servo backup</source>
        <translation>Servo-Sicherung öffnen</translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation>%1 geöffnet.</translation>
    </message>
    <message>
        <source>Compare with a servo backup</source>
        <translation>Mit einer Servo-Sicherung vergleichen</translation>
    </message>
    <message>
        <source>Comparing with the servos failed: %1</source>
        <translation>Vergleich mit den Servos fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>the servos</source>
        <translation>die Servos</translation>
    </message>
    <message>
        <source>Not restored: read-only, the servo&apos;s state (torque, goal, lock) or absent on one side</source>
        <translation>Nicht wiederhergestellt: nur lesbar, Zustand des Servos (Drehmoment, Ziel, Sperre) oder auf einer Seite nicht vorhanden</translation>
    </message>
    <message>
        <source>EEPROM</source>
        <translation>EEPROM</translation>
    </message>
    <message>
        <source>RAM</source>
        <translation>RAM</translation>
    </message>
    <message>
        <source>The backup and %1 hold the same configuration.</source>
        <translation>Die Sicherung und %1 haben dieselbe Konfiguration.</translation>
    </message>
    <message>
        <source>Registers that differ between the backup and %1: %2.</source>
        <translation>Register, die sich zwischen der Sicherung und %1 unterscheiden: %2.</translation>
    </message>
    <message>
        <source>Tick the registers to restore first.</source>
        <translation>Zuerst die wiederherzustellenden Register anhaken.</translation>
    </message>
    <message>
        <source>Restore registers</source>
        <translation>Register wiederherstellen</translation>
    </message>
    <message numerus="yes">
        <source>Write %n register(s) of the backup to the servos (IDs %1)?

Each servo&apos;s torque is switched off first; EEPROM registers are unlocked, written, locked and read back; ID and baud changes come last.</source>
        <translation>
            <numerusform>%n Register der Sicherung auf die Servos (IDs %1) schreiben?

Das Drehmoment jedes Servos wird zuerst abgeschaltet; EEPROM-Register werden entsperrt, geschrieben, gesperrt und zurückgelesen; ID- und Baudänderungen kommen zuletzt.</numerusform>
            <numerusform>%n Register der Sicherung auf die Servos (IDs %1) schreiben?

Das Drehmoment jedes Servos wird zuerst abgeschaltet; EEPROM-Register werden entsperrt, geschrieben, gesperrt und zurückgelesen; ID- und Baudänderungen kommen zuletzt.</numerusform>
        </translation>
    </message>
    <message>
        <source>Restoring…</source>
        <translation>Stelle wieder her…</translation>
    </message>
</context>
<context>
    <name>dextra::BusMonitorPanel</name>
    <message>
        <source>Monitor the bus</source>
        <translation>Bus beobachten</translation>
    </message>
    <message>
        <source>Show every frame on the hand&apos;s connection (off: nothing is recorded)</source>
        <translation>Jeden Rahmen auf der Verbindung zur Hand zeigen (aus: nichts wird aufgezeichnet)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <source>every ID</source>
        <translation>jede ID</translation>
    </message>
    <message>
        <source>every instruction</source>
        <translation>jeder Befehl</translation>
    </message>
    <message>
        <source>errors only</source>
        <translation>nur Fehler</translation>
    </message>
    <message>
        <source>Rejected bytes and replies with a status bit set</source>
        <translation>Verworfene Bytes und Antworten mit gesetztem Statusbit</translation>
    </message>
    <message>
        <source>Capture…</source>
        <translation>Mitschneiden…</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>time (µs)</source>
        <translation>Zeit (µs)</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>Richtung</translation>
    </message>
    <message>
        <source>instruction</source>
        <translation>Befehl</translation>
    </message>
    <message>
        <source>decoded</source>
        <translation>dekodiert</translation>
    </message>
    <message>
        <source>bytes</source>
        <translation>Bytes</translation>
    </message>
    <message>
        <source>checksum</source>
        <translation>Prüfsumme</translation>
    </message>
    <message>
        <source>round trip (µs)</source>
        <translation>Umlaufzeit (µs)</translation>
    </message>
    <message>
        <source>sent by</source>
        <translation>gesendet von</translation>
    </message>
    <message>
        <source>hex bytes, e.g. FC 08 (READ: the length)</source>
        <translation>Hex-Bytes, z. B. FC 08 (READ: die Länge)</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>Senden</translation>
    </message>
    <message>
        <source>One request through the bus&apos;s own path: the soft limits apply</source>
        <translation>Eine Anfrage über den Weg des Busses: die Software-Grenzen gelten</translation>
    </message>
    <message>
        <source>Packet</source>
        <translation>Paket</translation>
    </message>
    <message>
        <source>address</source>
        <translation>Adresse</translation>
    </message>
    <message>
        <source>reply</source>
        <translation>Antwort</translation>
    </message>
    <message>
        <source>ok</source>
        <translation>ok</translation>
    </message>
    <message>
        <source>rejected: %1</source>
        <translation>verworfen: %1</translation>
    </message>
    <message>
        <source>%1 frames seen, %2 dropped from the ring</source>
        <translation>%1 Rahmen gesehen, %2 aus dem Ringpuffer verworfen</translation>
    </message>
    <message>
        <source>Capture stopped.</source>
        <translation>Mitschnitt beendet.</translation>
    </message>
    <message>
        <source>Capture the bus to</source>
        <translation>Bus mitschneiden nach</translation>
    </message>
    <message>
        <source>Bus captures (*.capture)</source>
        <translation>Bus-Mitschnitte (*.capture)</translation>
    </message>
    <message>
        <source>Stop capture</source>
        <translation>Mitschnitt beenden</translation>
    </message>
    <message>
        <source>Capturing every frame to %1.</source>
        <translation>Jeder Rahmen wird nach %1 mitgeschnitten.</translation>
    </message>
    <message>
        <source>Packet data: &apos;%1&apos; is not hex bytes</source>
        <translation>Paketdaten: &apos;%1&apos; sind keine Hex-Bytes</translation>
    </message>
    <message>
        <source>Packet data: a write needs at least one byte</source>
        <translation>Paketdaten: ein Schreibbefehl braucht mindestens ein Byte</translation>
    </message>
    <message>
        <source>Packet data: READ takes one byte, the length (1–%1)</source>
        <translation>Paketdaten: READ nimmt ein Byte, die Länge (1–%1)</translation>
    </message>
    <message>
        <source>%1 to servo %2 sent.</source>
        <translation>%1 an Servo %2 gesendet.</translation>
    </message>
</context>
<context>
    <name>dextra::BusSession</name>
    <message>
        <source>Not connected to the hand.</source>
        <translation>Nicht mit der Hand verbunden.</translation>
    </message>
    <message>
        <source>Disconnected; torque switched off.</source>
        <translation>Getrennt; Drehmoment abgeschaltet.</translation>
    </message>
    <message>
        <source>The link failed during the scan.</source>
        <translation>Die Verbindung ist während des Scans abgebrochen.</translation>
    </message>
    <message>
        <source>Not connected: nothing to stop.</source>
        <translation>Nicht verbunden: nichts anzuhalten.</translation>
    </message>
    <message>
        <source>Emergency stop: torque off on every servo.</source>
        <translation>Not-Aus: Drehmoment an allen Servos abgeschaltet.</translation>
    </message>
    <message>
        <source>The link failed while logging: %1</source>
        <translation>Die Verbindung ist während der Aufzeichnung abgebrochen: %1</translation>
    </message>
    <message>
        <source>Servo %1 is now ID %2.</source>
        <translation>Servo %1 hat jetzt die ID %2.</translation>
    </message>
    <message>
        <source>Servo %1: the present position is now 2048.</source>
        <translation>Servo %1: die aktuelle Position ist jetzt 2048.</translation>
    </message>
    <message>
        <source>Speed test: %1</source>
        <translation>Geschwindigkeitstest: %1</translation>
    </message>
    <message>
        <source>Scanning IDs %1–%2 at %3 baud…</source>
        <translation>IDs %1–%2 werden bei %3 Baud gescannt…</translation>
    </message>
    <message>
        <source>Scan across baud rates cancelled.</source>
        <translation>Scan über alle Baudraten abgebrochen.</translation>
    </message>
    <message>
        <source>ID %1 at %2</source>
        <translation>ID %1 bei %2</translation>
    </message>
    <message>
        <source>Servos answer at different baud rates (%1); staying at %2 baud. Set them to one rate in the control table (register 6) to use them together.</source>
        <translation>Die Servos antworten mit unterschiedlichen Baudraten (%1); es bleibt bei %2 Baud. Um sie gemeinsam zu verwenden, in der Steuertabelle (Register 6) alle auf dieselbe Rate einstellen.</translation>
    </message>
    <message>
        <source>Servo %1 now talks at %2 baud and the link followed. Servos still at the old rate no longer answer until they are changed too (or scan with every baud rate).</source>
        <translation>Servo %1 spricht jetzt mit %2 Baud, und die Verbindung ist gefolgt. Servos mit der alten Rate antworten nicht mehr, bis sie ebenfalls umgestellt sind (oder mit allen Baudraten scannen).</translation>
    </message>
    <message>
        <source>Torque is off on servo %1: goal %2 was written but nothing moves, and switching torque on holds the present position. Switch torque on, then send the goal again.</source>
        <translation>Das Drehmoment von Servo %1 ist aus: Ziel %2 wurde geschrieben, aber nichts bewegt sich, und das Einschalten des Drehmoments hält die aktuelle Position. Drehmoment einschalten, dann das Ziel erneut senden.</translation>
    </message>
    <message>
        <source>Servo %1: no intact position in the reply.</source>
        <translation>Servo %1: keine unversehrte Position in der Antwort.</translation>
    </message>
    <message>
        <source>The link failed while reading the servos&apos; health: %1</source>
        <translation>Die Verbindung ist beim Lesen des Servozustands ausgefallen: %1</translation>
    </message>
    <message>
        <source>The link failed while the guard acted.</source>
        <translation>Die Verbindung ist ausgefallen, während der Schutz eingriff.</translation>
    </message>
</context>
<context>
    <name>dextra::CalibrationPanel</name>
    <message>
        <source>Motor %1</source>
        <translation>Motor %1</translation>
    </message>
    <message>
        <source>Record extension</source>
        <translation>Streckung aufnehmen</translation>
    </message>
    <message>
        <source>Record flexion</source>
        <translation>Beugung aufnehmen</translation>
    </message>
    <message>
        <source>Build calibration</source>
        <translation>Kalibrierung erstellen</translation>
    </message>
    <message>
        <source>Jog the finger to full extension first</source>
        <translation>Den Finger zuerst schrittweise in volle Streckung fahren</translation>
    </message>
    <message>
        <source>Jog the finger onto the palm first</source>
        <translation>Den Finger zuerst schrittweise bis auf die Handfläche fahren</translation>
    </message>
    <message>
        <source>Lever angle θ_A at the recorded extension (the reference pose)</source>
        <translation>Hebelwinkel θ_A bei der aufgenommenen Streckung (die Referenzpose)</translation>
    </message>
    <message>
        <source>θ_A at extension</source>
        <translation>θ_A bei Streckung</translation>
    </message>
    <message>
        <source>Apply design</source>
        <translation>Entwurf anwenden</translation>
    </message>
    <message>
        <source>Drive both motors to θ_A0 (extension), then use Flexion for θ_A0 + Δθ_A + over-flex</source>
        <translation>Beide Motoren auf θ_A0 (Streckung) fahren, dann mit „Beugung“ auf θ_A0 + Δθ_A + Überbeugung</translation>
    </message>
    <message>
        <source>Over-flex</source>
        <translation>Überbeugung</translation>
    </message>
    <message>
        <source>1. Give each servo its ID and run the midpoint calibration (Control table tab), one servo on the bus at a time. 2. Jog to extension and record, jog to flexion and record. 3. Build: the direction and soft limits follow. 4. Apply the design.</source>
        <translation>1. Jedem Servo seine ID geben und die Mittelpunkt-Kalibrierung ausführen (Reiter Steuertabelle), immer nur ein Servo am Bus. 2. In die Streckung fahren und aufnehmen, in die Beugung fahren und aufnehmen. 3. Erstellen: Drehrichtung und Software-Grenzen ergeben sich daraus. 4. Den Entwurf anwenden.</translation>
    </message>
    <message>
        <source>No position from motor %1 yet.</source>
        <translation>Noch keine Position von Motor %1.</translation>
    </message>
    <message>
        <source>Motor %1: record extension and flexion first.</source>
        <translation>Motor %1: zuerst Streckung und Beugung aufnehmen.</translation>
    </message>
    <message>
        <source>Motor %1: %2</source>
        <translation>Motor %1: %2</translation>
    </message>
    <message>
        <source>Motor %1 calibrated: direction %2, soft limits %3…%4.</source>
        <translation>Motor %1 kalibriert: Richtung %2, Software-Grenzen %3…%4.</translation>
    </message>
    <message>
        <source>No feasible design stroke to apply.</source>
        <translation>Kein realisierbarer Hub des Entwurfs zum Anwenden.</translation>
    </message>
    <message>
        <source>Apply design refused: %1</source>
        <translation>Anwenden des Entwurfs abgelehnt: %1</translation>
    </message>
    <message>
        <source>Driving to the design&apos;s extension θ_A0 = %1°.</source>
        <translation>Fahre in die Streckung des Entwurfs θ_A0 = %1°.</translation>
    </message>
    <message>
        <source>extension %1, flexion %2</source>
        <translation>Streckung %1, Beugung %2</translation>
    </message>
    <message>
        <source>ID %1: step %2 ↔ θ_A %3°, direction %4, limits %5…%6</source>
        <translation>ID %1: Schritt %2 ↔ θ_A %3°, Richtung %4, Grenzen %5…%6</translation>
    </message>
</context>
<context>
    <name>dextra::CalibrationWizard</name>
    <message>
        <source>1. Servo IDs, one servo at a time</source>
        <translation>1. Servo-IDs, ein Servo nach dem anderen</translation>
    </message>
    <message>
        <source>Connect only one servo to the bus (unplug the other), then Scan. Give the servo found the ID of the motor it drives. Then connect the other servo alone and repeat. Two servos with the same ID answer on top of each other, so an ID that already answers is refused.</source>
        <translation>Nur einen Servo an den Bus anschließen (den anderen abstecken), dann „Scannen“. Dem gefundenen Servo die ID des Motors geben, den er antreibt. Danach den anderen Servo allein anschließen und den Vorgang wiederholen. Zwei Servos mit derselben ID antworten gleichzeitig und überlagern sich, daher wird eine ID, die bereits antwortet, abgelehnt.</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Scannen</translation>
    </message>
    <message>
        <source>The IDs are right already: skip this step</source>
        <translation>Die IDs stimmen bereits: diesen Schritt überspringen</translation>
    </message>
    <message>
        <source>Servo found</source>
        <translation>Gefundener Servo</translation>
    </message>
    <message>
        <source>Make it motor %1 (ID %2)</source>
        <translation>Zu Motor %1 machen (ID %2)</translation>
    </message>
    <message>
        <source>ID %1 (model %2, firmware %3.%4)</source>
        <translation>ID %1 (Modell %2, Firmware %3.%4)</translation>
    </message>
    <message>
        <source>Scanning IDs 0–253…</source>
        <translation>IDs 0–253 werden gescannt…</translation>
    </message>
    <message>
        <source>Not scanned yet.</source>
        <translation>Noch nicht gescannt.</translation>
    </message>
    <message>
        <source>No servo answered. Check power, wiring and baud rate.</source>
        <translation>Kein Servo hat geantwortet. Stromversorgung, Verkabelung und Baudrate prüfen.</translation>
    </message>
    <message>
        <source>Found: %1</source>
        <translation>Gefunden: %1</translation>
    </message>
    <message>
        <source>More than one servo answers: for an ID change, leave only one on the bus.</source>
        <translation>Mehr als ein Servo antwortet: für eine ID-Änderung nur einen am Bus lassen.</translation>
    </message>
    <message>
        <source>✓ ID %1 answers</source>
        <translation>✓ ID %1 antwortet</translation>
    </message>
    <message>
        <source>ID %1 not seen yet</source>
        <translation>ID %1 noch nicht gefunden</translation>
    </message>
    <message>
        <source>2. Mid-point calibration</source>
        <translation>2. Mittelpunkt-Kalibrierung</translation>
    </message>
    <message>
        <source>Per servo: switch its torque off, move the lever by hand to the middle of its travel (finger half flexed) and hold it still, then Set mid-point: that position becomes step 2048, so the travel stays clear of the encoder&apos;s 0/4095 wrap.</source>
        <translation>Für jeden Servo: sein Drehmoment abschalten, den Hebel von Hand in die Mitte seines Verfahrwegs bewegen (Finger halb gebeugt) und stillhalten, dann „Mittelpunkt setzen“: Diese Position wird zu Schritt 2048, sodass der Verfahrweg den 0/4095-Überlauf des Encoders nicht berührt.</translation>
    </message>
    <message>
        <source>Torque off</source>
        <translation>Drehmoment aus</translation>
    </message>
    <message>
        <source>Lever at mid: set mid-point</source>
        <translation>Hebel in der Mitte: Mittelpunkt setzen</translation>
    </message>
    <message>
        <source>Motor %1 (ID %2)</source>
        <translation>Motor %1 (ID %2)</translation>
    </message>
    <message>
        <source>The servos are centred already: skip this step</source>
        <translation>Die Servos sind bereits zentriert: diesen Schritt überspringen</translation>
    </message>
    <message>
        <source>position %1</source>
        <translation>Position %1</translation>
    </message>
    <message>
        <source>✓ centred</source>
        <translation>✓ zentriert</translation>
    </message>
    <message>
        <source>3. Motor %1 (ID %2): extension and flexion</source>
        <translation>3. Motor %1 (ID %2): Streckung und Beugung</translation>
    </message>
    <message>
        <source>Switch torque on and jog until the finger is fully extended, Record extension; jog until it lies on the palm, Record flexion. With torque off you can move the lever by hand instead. Goals outside the present soft limits are refused; Next switches this motor&apos;s torque off.</source>
        <translation>Drehmoment einschalten und schrittweise verfahren, bis der Finger ganz gestreckt ist, dann „Streckung aufnehmen“; verfahren, bis er auf der Handfläche liegt, dann „Beugung aufnehmen“. Bei abgeschaltetem Drehmoment lässt sich der Hebel stattdessen von Hand bewegen. Ziele außerhalb der aktuellen Software-Grenzen werden abgelehnt; „Weiter“ schaltet das Drehmoment dieses Motors ab.</translation>
    </message>
    <message>
        <source>Torque on</source>
        <translation>Drehmoment ein</translation>
    </message>
    <message>
        <source>Jog</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <source>Record extension</source>
        <translation>Streckung aufnehmen</translation>
    </message>
    <message>
        <source>Record flexion</source>
        <translation>Beugung aufnehmen</translation>
    </message>
    <message>
        <source>Position %1</source>
        <translation>Position %1</translation>
    </message>
    <message>
        <source>Switch torque on to jog</source>
        <translation>Zum Verfahren das Drehmoment einschalten</translation>
    </message>
    <message>
        <source>extension %1 · flexion %2</source>
        <translation>Streckung %1 · Beugung %2</translation>
    </message>
    <message>
        <source>Position %1 is outside the present soft limits %2…%3 (the old calibration): jogs there are refused. Move the lever by hand with torque off and record.</source>
        <translation>Position %1 liegt außerhalb der aktuellen Software-Grenzen %2…%3 (der alten Kalibrierung): Verfahren dorthin wird abgelehnt. Den Hebel bei abgeschaltetem Drehmoment von Hand bewegen und aufnehmen.</translation>
    </message>
    <message>
        <source>Present soft limits (until the new calibration is saved): %1…%2</source>
        <translation>Aktuelle Software-Grenzen (bis die neue Kalibrierung gespeichert ist): %1…%2</translation>
    </message>
    <message>
        <source>4. Direction and reference pose</source>
        <translation>4. Richtung und Referenzpose</translation>
    </message>
    <message>
        <source>θ_A grows during flexion, so the direction is the sign of flexion − extension. Give the lever angle θ_A at the recorded extension (default: the design&apos;s θ_A0). The soft limits are the recorded travel plus a 20-step margin.</source>
        <translation>θ_A wächst bei der Beugung, daher ist die Richtung das Vorzeichen von Beugung − Streckung. Den Hebelwinkel θ_A bei der aufgenommenen Streckung angeben (Standard: θ_A0 des Entwurfs). Die Software-Grenzen sind der aufgenommene Verfahrweg plus ein Rand von 20 Schritten.</translation>
    </message>
    <message>
        <source>θ_A at extension</source>
        <translation>θ_A bei Streckung</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <source>Recorded: extension %1, flexion %2
Direction: %3 (steps %4 during flexion)
Soft limits: %5…%6
θ_A = %7° %8 (step − %9) · 360°/4096
θ_A at flexion: %10°, travel %11°</source>
        <translation>Aufgenommen: Streckung %1, Beugung %2
Richtung: %3 (Schritte %4 bei der Beugung)
Software-Grenzen: %5…%6
θ_A = %7° %8 (Schritt − %9) · 360°/4096
θ_A bei Beugung: %10°, Verfahrweg %11°</translation>
    </message>
    <message>
        <source>grow</source>
        <translation>steigen</translation>
    </message>
    <message>
        <source>fall</source>
        <translation>fallen</translation>
    </message>
    <message>
        <source>5. Save and apply the design</source>
        <translation>5. Speichern und Entwurf anwenden</translation>
    </message>
    <message>
        <source>Save writes both calibrations into the design file&apos;s motors section (one step Edit ▸ Undo reverts) and makes their soft limits active. Then, optionally, drive to the design&apos;s θ_A0 and flex to θ_A0 + Δθ_A + over-flex. Finish saves too.</source>
        <translation>„In Entwurf speichern“ schreibt beide Kalibrierungen in den motors-Abschnitt der Entwurfsdatei (ein Schritt Bearbeiten ▸ Rückgängig macht das rückgängig) und aktiviert ihre Software-Grenzen. Danach optional auf θ_A0 des Entwurfs fahren und auf θ_A0 + Δθ_A + Überbeugung beugen. „Abschließen“ speichert ebenfalls.</translation>
    </message>
    <message>
        <source>Save into the design</source>
        <translation>In Entwurf speichern</translation>
    </message>
    <message>
        <source>Drive to θ_A0</source>
        <translation>Auf θ_A0 fahren</translation>
    </message>
    <message>
        <source>Flex to θ_A0 + Δθ_A + over-flex</source>
        <translation>Auf θ_A0 + Δθ_A + Überbeugung beugen</translation>
    </message>
    <message>
        <source>Over-flex</source>
        <translation>Überbeugung</translation>
    </message>
    <message>
        <source>Apply design (optional)</source>
        <translation>Entwurf anwenden (optional)</translation>
    </message>
    <message>
        <source>✓ Saved into the design; the new soft limits are active.</source>
        <translation>✓ In den Entwurf gespeichert; die neuen Software-Grenzen sind aktiv.</translation>
    </message>
    <message>
        <source>Not saved yet.</source>
        <translation>Noch nicht gespeichert.</translation>
    </message>
    <message>
        <source>The design: θ_A0 = %1°, Δθ_A = %2°.</source>
        <translation>Der Entwurf: θ_A0 = %1°, Δθ_A = %2°.</translation>
    </message>
    <message>
        <source>The design has no feasible stroke to apply.</source>
        <translation>Der Entwurf hat keinen realisierbaren Hub zum Anwenden.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation>NOT-AUS (Esc)</translation>
    </message>
    <message>
        <source>Calibration wizard</source>
        <translation>Kalibrierungsassistent</translation>
    </message>
    <message>
        <source>Torque off on every servo; Resume in the Control workspace</source>
        <translation>Drehmoment an allen Servos abschalten; „Fortsetzen“ im Arbeitsbereich Steuerung</translation>
    </message>
    <message>
        <source>Emergency stop: switching torque off. Resume in the Control workspace to move again.</source>
        <translation>Not-Aus: Drehmoment wird abgeschaltet. Zum erneuten Bewegen im Arbeitsbereich Steuerung „Fortsetzen“ wählen.</translation>
    </message>
    <message>
        <source>record extension and flexion first</source>
        <translation>zuerst Streckung und Beugung aufnehmen</translation>
    </message>
    <message>
        <source>Servo %1 has that ID already.</source>
        <translation>Servo %1 hat diese ID bereits.</translation>
    </message>
    <message>
        <source>Changing servo %1 to ID %2…</source>
        <translation>Servo %1 erhält die ID %2…</translation>
    </message>
    <message>
        <source>Motor %1: torque off. Move the lever to the middle of its travel and hold it still.</source>
        <translation>Motor %1: Drehmoment aus. Den Hebel in die Mitte seines Verfahrwegs bewegen und stillhalten.</translation>
    </message>
    <message>
        <source>Motor %1: mid-point calibration…</source>
        <translation>Motor %1: Mittelpunkt-Kalibrierung…</translation>
    </message>
    <message>
        <source>No position from motor %1 yet.</source>
        <translation>Noch keine Position von Motor %1.</translation>
    </message>
    <message>
        <source>Motor %1: flexion recorded at step %2.</source>
        <translation>Motor %1: Beugung bei Schritt %2 aufgenommen.</translation>
    </message>
    <message>
        <source>Motor %1: extension recorded at step %2.</source>
        <translation>Motor %1: Streckung bei Schritt %2 aufgenommen.</translation>
    </message>
    <message>
        <source>Nothing to save: %1</source>
        <translation>Nichts zu speichern: %1</translation>
    </message>
    <message>
        <source>Calibration saved into the design: motor 1 limits %1…%2, motor 2 limits %3…%4.</source>
        <translation>Kalibrierung in den Entwurf gespeichert: Grenzen von Motor 1 %1…%2, von Motor 2 %3…%4.</translation>
    </message>
    <message>
        <source>Apply design refused: %1</source>
        <translation>Anwenden des Entwurfs abgelehnt: %1</translation>
    </message>
    <message>
        <source>Driving to θ_A0 = %1°: goals %2, %3.</source>
        <translation>Fahre auf θ_A0 = %1°: Ziele %2, %3.</translation>
    </message>
    <message>
        <source>Not connected%1. The bus steps are disabled; reconnect in the Control workspace (what was recorded is kept).</source>
        <translation>Nicht verbunden%1. Die Schritte am Bus sind deaktiviert; im Arbeitsbereich Steuerung neu verbinden (bereits Aufgenommenes bleibt erhalten).</translation>
    </message>
    <message>
        <source>Connected to the hand.</source>
        <translation>Mit der Hand verbunden.</translation>
    </message>
    <message>
        <source>Switches this servo&apos;s torque off (or on again); the label says what a click does</source>
        <translation>Schaltet das Drehmoment dieses Servos aus (oder wieder ein); die Beschriftung sagt, was ein Klick bewirkt</translation>
    </message>
    <message>
        <source> · torque on</source>
        <translation> · Drehmoment an</translation>
    </message>
    <message>
        <source> · torque off</source>
        <translation> · Drehmoment aus</translation>
    </message>
    <message>
        <source>Flexing to θ_A0 + Δθ_A + %1°: goals %2, %3.</source>
        <translation>Beuge auf θ_A0 + Δθ_A + %1°: Ziele %2, %3.</translation>
    </message>
    <message>
        <source>The recorded travel %1° is shorter than the design&apos;s stroke plus over-flex (%2° + %3° = %4°): Apply design will be refused (%5). Jog further onto the palm and record flexion again, or lower the over-flex on the last page.</source>
        <translation>Der aufgezeichnete Weg %1° ist kürzer als der Hub des Entwurfs plus Überbeugung (%2° + %3° = %4°): „Entwurf anwenden“ wird abgelehnt (%5). Weiter auf die Handfläche fahren und die Beugung erneut aufzeichnen, oder auf der letzten Seite die Überbeugung verringern.</translation>
    </message>
    <message>
        <source>Apply design will be refused: %1</source>
        <translation>„Entwurf anwenden“ wird abgelehnt: %1</translation>
    </message>
</context>
<context>
    <name>dextra::ComparePanel</name>
    <message>
        <source>Pin current as reference</source>
        <translation>Aktuellen Entwurf als Referenz festhalten</translation>
    </message>
    <message>
        <source>Clear reference</source>
        <translation>Referenz entfernen</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <source>Current</source>
        <translation>Aktuell</translation>
    </message>
    <message>
        <source>Current / reference</source>
        <translation>Aktuell / Referenz</translation>
    </message>
    <message>
        <source>R_A</source>
        <translation>R_A</translation>
    </message>
    <message>
        <source>cos φ0</source>
        <translation>cos φ0</translation>
    </message>
    <message>
        <source>Δθ_A</source>
        <translation>Δθ_A</translation>
    </message>
    <message>
        <source>J</source>
        <translation>J</translation>
    </message>
    <message>
        <source>Pin a design, then edit it: canvas ghost, dashed curves and this table compare.</source>
        <translation>Einen Entwurf festhalten und dann bearbeiten: Schattenbild auf der Zeichenfläche, gestrichelte Kurven und diese Tabelle vergleichen.</translation>
    </message>
    <message>
        <source>%1 (difference)</source>
        <translation>%1 (Differenz)</translation>
    </message>
    <message>
        <source>Ratios: current over reference, each at its optimal start angle.</source>
        <translation>Verhältnisse: aktuell zu Referenz, jeweils bei ihrem optimalen Startwinkel.</translation>
    </message>
    <message>
        <source>at equal cos φ0 =</source>
        <translation>bei gleichem cos φ0 =</translation>
    </message>
    <message>
        <source>Compare both designs at the start angle where cos φ0 has this value (Table IV), instead of each at its optimal start angle</source>
        <translation>Beide Entwürfe bei dem Startwinkel vergleichen, an dem cos φ0 diesen Wert hat (Tabelle IV), statt jeden bei seinem optimalen Startwinkel</translation>
    </message>
    <message>
        <source>Ratios: current over reference, both where cos φ0 = %1 (θ_A0 %2 and %3).</source>
        <translation>Verhältnisse: aktuell durch Referenz, beide bei cos φ0 = %1 (θ_A0 %2 und %3).</translation>
    </message>
    <message>
        <source>unreachable</source>
        <translation>nicht erreichbar</translation>
    </message>
    <message>
        <source>The current design never starts at cos φ0 = %1: %2</source>
        <translation>Der aktuelle Entwurf beginnt nie bei cos φ0 = %1: %2</translation>
    </message>
    <message>
        <source>The reference never starts at cos φ0 = %1: %2</source>
        <translation>Die Referenz beginnt nie bei cos φ0 = %1: %2</translation>
    </message>
</context>
<context>
    <name>dextra::ControlTablePanel</name>
    <message>
        <source>Read all</source>
        <translation>Alle lesen</translation>
    </message>
    <message>
        <source>Change ID</source>
        <translation>ID ändern</translation>
    </message>
    <message>
        <source>Midpoint calibration</source>
        <translation>Mittelpunkt-Kalibrierung</translation>
    </message>
    <message>
        <source>ID </source>
        <translation>ID </translation>
    </message>
    <message>
        <source>new ID </source>
        <translation>neue ID </translation>
    </message>
    <message>
        <source>Unlock, write the ID, lock at the new ID. Refused if the new ID already answers: have only this servo on the bus.</source>
        <translation>Entsperren, ID schreiben, unter der neuen ID sperren. Wird abgelehnt, wenn die neue ID bereits antwortet: nur diesen Servo am Bus anschließen.</translation>
    </message>
    <message>
        <source>Torque off, wait until still, then the present position becomes 2048 (register 40 = 128).</source>
        <translation>Drehmoment aus, warten bis Stillstand, dann wird die aktuelle Position zu 2048 (Register 40 = 128).</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>Adresse</translation>
    </message>
    <message>
        <source>Register</source>
        <translation>Register</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>Bereich</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Wertebereich</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>EEPROM</source>
        <translation>EEPROM</translation>
    </message>
    <message>
        <source>RAM</source>
        <translation>RAM</translation>
    </message>
    <message>
        <source>, read-only</source>
        <translation>, schreibgeschützt</translation>
    </message>
    <message>
        <source>EEPROM writes are done unlocked and locked again, only when the value differs, and are read back. Switch torque off before changing limits or the offset.</source>
        <translation>EEPROM-Schreibzugriffe erfolgen entsperrt und werden wieder gesperrt, nur wenn sich der Wert unterscheidet, und werden zurückgelesen. Vor dem Ändern von Grenzen oder Offset das Drehmoment abschalten.</translation>
    </message>
</context>
<context>
    <name>dextra::ControlWorkspace</name>
    <message>
        <source>Stop recording</source>
        <translation>Aufzeichnung beenden</translation>
    </message>
    <message>
        <source>Record CSV…</source>
        <translation>CSV aufzeichnen…</translation>
    </message>
    <message>
        <source>A serial port (the bus adapter), a dextra-sim pseudo-terminal, or the simulated hand</source>
        <translation>Eine serielle Schnittstelle (der Bus-Adapter), ein dextra-sim-Pseudoterminal oder die simulierte Hand</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Scannen</translation>
    </message>
    <message>
        <source>EMERGENCY STOP (Esc)</source>
        <translation>NOT-AUS (Esc)</translation>
    </message>
    <message>
        <source>Torque off on every servo</source>
        <translation>Drehmoment an allen Servos abschalten</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>Allow goals and torque again after an emergency stop</source>
        <translation>Nach einem Not-Aus Zielpositionen und Drehmoment wieder zulassen</translation>
    </message>
    <message>
        <source>Emergency stop cleared: switch torque on to move again.</source>
        <translation>Not-Aus aufgehoben: Drehmoment einschalten, um wieder zu bewegen.</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Anschluss</translation>
    </message>
    <message>
        <source>Baud</source>
        <translation>Baud</translation>
    </message>
    <message>
        <source> steps/s</source>
        <translation> Schritte/s</translation>
    </message>
    <message>
        <source>maximum</source>
        <translation>Maximum</translation>
    </message>
    <message>
        <source>Register 41: 100 steps/s² per count; 0 = the servo&apos;s maximum</source>
        <translation>Register 41: 100 Schritte/s² pro Zählwert; 0 = Maximum des Servos</translation>
    </message>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation>
            <numerusform>%n Schritt</numerusform>
            <numerusform>%n Schritte</numerusform>
        </translation>
    </message>
    <message>
        <source>Arrow keys: ←/→ jog the selected motor, ↑/↓ select motor 1/2</source>
        <translation>Pfeiltasten: ←/→ verfahren den gewählten Motor schrittweise, ↑/↓ wählen Motor 1/2</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Acceleration</source>
        <translation>Beschleunigung</translation>
    </message>
    <message>
        <source>Arrow-key step</source>
        <translation>Schrittweite der Pfeiltasten</translation>
    </message>
    <message>
        <source>Rock</source>
        <translation>Stein</translation>
    </message>
    <message>
        <source>Paper</source>
        <translation>Papier</translation>
    </message>
    <message>
        <source>Scissors</source>
        <translation>Schere</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>Sync-read rate of both servos (applies when polling restarts)</source>
        <translation>Sync-Read-Rate beider Servos (gilt ab dem nächsten Neustart der Abfrage)</translation>
    </message>
    <message>
        <source>Pause plot</source>
        <translation>Diagramm anhalten</translation>
    </message>
    <message>
        <source>Not connected. The simulated hand is the default port.</source>
        <translation>Nicht verbunden. Die simulierte Hand ist der Standardanschluss.</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>Rate</translation>
    </message>
    <message numerus="yes">
        <source>Speed test running on servo %1 (%n trial(s)); Esc stops it.</source>
        <translation>
            <numerusform>Geschwindigkeitstest läuft auf Servo %1 (%n Versuch); Esc bricht ab.</numerusform>
            <numerusform>Geschwindigkeitstest läuft auf Servo %1 (%n Versuche); Esc bricht ab.</numerusform>
        </translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>Speed test</source>
        <translation>Geschwindigkeitstest</translation>
    </message>
    <message>
        <source>Control table</source>
        <translation>Steuertabelle</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation>Simulierte Hand</translation>
    </message>
    <message>
        <source>Connecting to the simulated hand…</source>
        <translation>Verbindung zur simulierten Hand wird hergestellt…</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Verbindung zu %1 wird hergestellt…</translation>
    </message>
    <message>
        <source>Emergency stop: switching torque off…</source>
        <translation>Not-Aus: Drehmoment wird abgeschaltet…</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>Connected: %1. Scanning…</source>
        <translation>Verbunden: %1. Scan läuft…</translation>
    </message>
    <message>
        <source>ID %1 (model %2, firmware %3.%4)</source>
        <translation>ID %1 (Modell %2, Firmware %3.%4)</translation>
    </message>
    <message>
        <source>Found %1.</source>
        <translation>Gefunden: %1.</translation>
    </message>
    <message numerus="yes">
        <source> Calibrated ID(s) %1 did not answer.</source>
        <translation>
            <numerusform> Kalibrierte ID %1 hat nicht geantwortet.</numerusform>
            <numerusform> Kalibrierte IDs %1 haben nicht geantwortet.</numerusform>
        </translation>
    </message>
    <message>
        <source>Recording stopped.</source>
        <translation>Aufzeichnung beendet.</translation>
    </message>
    <message>
        <source>Record to CSV</source>
        <translation>In CSV aufzeichnen</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Recording to %1 (flushed every 50 ms).</source>
        <translation>Aufzeichnung in %1 (alle 50 ms geschrieben).</translation>
    </message>
    <message>
        <source>timeouts %1 · checksum errors %2 · refused %3</source>
        <translation>Zeitüberschreitungen %1 · Prüfsummenfehler %2 · abgelehnt %3</translation>
    </message>
    <message>
        <source>every baud rate</source>
        <translation>alle Baudraten</translation>
    </message>
    <message>
        <source>Try all eight Feetech rates (1 M … 38400 baud), about 6 s, and stay at the one where the servos answer</source>
        <translation>Alle acht Feetech-Raten (1 M … 38400 Baud) durchprobieren, etwa 6 s, und bei der Rate bleiben, auf der die Servos antworten</translation>
    </message>
    <message>
        <source>IDs 0–253</source>
        <translation>IDs 0–253</translation>
    </message>
    <message>
        <source>IDs 0–253 at any baud rate</source>
        <translation>IDs 0–253 bei allen Baudraten</translation>
    </message>
    <message>
        <source>Calibration wizard…</source>
        <translation>Kalibrierungsassistent…</translation>
    </message>
    <message>
        <source>IDs, mid-point, extension and flexion, direction and limits, step by step</source>
        <translation>IDs, Mittelpunkt, Streckung und Beugung, Richtung und Grenzen – Schritt für Schritt</translation>
    </message>
    <message>
        <source>IDs 0–20</source>
        <translation>IDs 0–20</translation>
    </message>
    <message>
        <source>ID %1 (model %2, firmware %3.%4, %5 baud)</source>
        <translation>ID %1 (Modell %2, Firmware %3.%4, %5 Baud)</translation>
    </message>
    <message>
        <source>No servo answered on %1. Check power and wiring, or scan with every baud rate.</source>
        <translation>Kein Servo hat auf %1 geantwortet. Stromversorgung und Verkabelung prüfen oder mit „alle Baudraten“ scannen.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP — torque is off on every servo. Nothing moves until you press Resume.</source>
        <translation>NOT-AUS — das Drehmoment ist an allen Servos aus. Nichts bewegt sich, bis Sie auf Fortsetzen drücken.</translation>
    </message>
    <message>
        <source>Bus monitor</source>
        <translation>Busmonitor</translation>
    </message>
    <message>
        <source>Backup</source>
        <translation>Sicherung</translation>
    </message>
    <message>
        <source>time (seconds)</source>
        <translation>Zeit (Sekunden)</translation>
    </message>
    <message>
        <source>Encoder position (steps)</source>
        <translation>Encoder-Position (Schritte)</translation>
    </message>
    <message>
        <source>Wheel: zoom · drag: pan · Shift+drag: zoom to a box · double-click: follow the newest %1 s again · right-click: cursors</source>
        <translation>Mausrad: Zoom · Ziehen: Verschieben · Umschalt+Ziehen: auf ein Rechteck zoomen · Doppelklick: wieder den neuesten %1 s folgen · Rechtsklick: Cursor</translation>
    </message>
    <message>
        <source>Motor %1</source>
        <translation>Motor %1</translation>
    </message>
    <message>
        <source>Alarm: %1</source>
        <translation>Alarm: %1</translation>
    </message>
    <message>
        <source>Health</source>
        <translation>Zustand</translation>
    </message>
</context>
<context>
    <name>dextra::DesignCanvas</name>
    <message>
        <source>O_A motor</source>
        <translation>O_A Motor</translation>
    </message>
    <message>
        <source>O_B</source>
        <translation>O_B</translation>
    </message>
    <message>
        <source>P_A</source>
        <translation>P_A</translation>
    </message>
    <message>
        <source>P_B</source>
        <translation>P_B</translation>
    </message>
    <message>
        <source>to finger</source>
        <translation>zum Finger</translation>
    </message>
    <message>
        <source>Pulley centre: drag to move L and H</source>
        <translation>Rollenmittelpunkt: ziehen, um L und H zu verschieben</translation>
    </message>
    <message>
        <source>Lever tip: drag for R_A and θ_A0 (Shift: R_A only, Ctrl: θ_A0 only)</source>
        <translation>Hebelspitze: ziehen für R_A und θ_A0 (Umschalt: nur R_A, Strg: nur θ_A0)</translation>
    </message>
    <message>
        <source>Pulley rim: drag to change R_B</source>
        <translation>Rollenrand: ziehen, um R_B zu ändern</translation>
    </message>
    <message>
        <source>φ = %1  (cos φ = %2)</source>
        <translation>φ = %1  (cos φ = %2)</translation>
    </message>
    <message>
        <source>no tangent: tip inside the pulley</source>
        <translation>keine Tangente: Spitze innerhalb der Rolle</translation>
    </message>
    <message>
        <source>Move pulley</source>
        <translation>Rolle verschieben</translation>
    </message>
    <message>
        <source>Change R_A</source>
        <translation>R_A ändern</translation>
    </message>
    <message>
        <source>Change start angle</source>
        <translation>Startwinkel ändern</translation>
    </message>
    <message>
        <source>Move lever tip</source>
        <translation>Hebelspitze verschieben</translation>
    </message>
    <message>
        <source>Change R_B</source>
        <translation>R_B ändern</translation>
    </message>
    <message>
        <source>grid: mm</source>
        <translation>Raster: mm</translation>
    </message>
    <message>
        <source>L = %1
H = %2</source>
        <translation>L = %1
H = %2</translation>
    </message>
    <message>
        <source>R_A = %1
θ_A0 = %2</source>
        <translation>R_A = %1
θ_A0 = %2</translation>
    </message>
    <message>
        <source>R_B = %1</source>
        <translation>R_B = %1</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>%1 kann nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>Dextra design</source>
        <translation>Dextra-Entwurf</translation>
    </message>
    <message>
        <source>Measured on the hand</source>
        <translation>An der Hand gemessen</translation>
    </message>
    <message>
        <source>L = %1
H = %2
optimal θ_A0 = %3
(at the optimum cos φ0, Δθ_A and J depend on R_A only)</source>
        <translation>L = %1
H = %2
optimales θ_A0 = %3
(im Optimum hängen cos φ0, Δθ_A und J nur von R_A ab)</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Millimetres, true scale; y up is drawn up.</source>
        <translation>Millimeter, maßstabsgetreu; y nach oben ist oben.</translation>
    </message>
    <message>
        <source>Measured stroke: %1</source>
        <translation>Gemessener Hub: %1</translation>
    </message>
    <message>
        <source>At the optimum both tip positions lie on one pulley tangent: the pull is this chord, Δθ_A* = 2·asin(ΔL/2R_A)</source>
        <translation>Im Optimum liegen beide Spitzenpositionen auf einer Tangente der Rolle: der Zug ist diese Sehne, Δθ_A* = 2·asin(ΔL/2R_A)</translation>
    </message>
    <message>
        <source>chord = ΔL (optimum)</source>
        <translation>Sehne = ΔL (Optimum)</translation>
    </message>
</context>
<context>
    <name>dextra::DesignMapView</name>
    <message>
        <source>cost J</source>
        <translation>Kosten J</translation>
    </message>
    <message>
        <source>Δθ_A (°)</source>
        <translation>Δθ_A (°)</translation>
    </message>
    <message>
        <source>stroke time (ms)</source>
        <translation>Hubzeit (ms)</translation>
    </message>
    <message>
        <source>force margin (×)</source>
        <translation>Kraftreserve (×)</translation>
    </message>
    <message>
        <source>feasible (1: closes)</source>
        <translation>machbar (1: schließt)</translation>
    </message>
    <message>
        <source>Computing the map…</source>
        <translation>Die Karte wird berechnet …</translation>
    </message>
    <message>
        <source>%1 (mm)</source>
        <translation>%1 (mm)</translation>
    </message>
    <message>
        <source>Centre on design</source>
        <translation>Auf Entwurf zentrieren</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source> cells</source>
        <translation> Zellen</translation>
    </message>
    <message>
        <source>Cells per axis (each one the optimal stroke of its design)</source>
        <translation>Zellen je Achse (jede der optimale Hub ihres Entwurfs)</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>Show</source>
        <translation>Zeige</translation>
    </message>
    <message>
        <source>Move on the design map</source>
        <translation>Auf der Entwurfskarte verschieben</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>Wird berechnet …</translation>
    </message>
    <message>
        <source>%1 × %2 designs, %3 with a value; click one to move there.</source>
        <translation>%1 × %2 Entwürfe, %3 mit Wert; einen anklicken, um dorthin zu gehen.</translation>
    </message>
    <message>
        <source>Refining (every %1th cell so far)…</source>
        <translation>Verfeinern (bisher jede %1. Zelle) …</translation>
    </message>
    <message>
        <source>The current design lies outside the map: Centre on design.</source>
        <translation>Der aktuelle Entwurf liegt außerhalb der Karte: Auf Entwurf zentrieren.</translation>
    </message>
    <message>
        <source>Cancelled: the map is unfinished.</source>
        <translation>Abgebrochen: die Karte ist unvollständig.</translation>
    </message>
    <message>
        <source>Cancelled: the map shown is the one before.</source>
        <translation>Abgebrochen: die gezeigte Karte ist die vorige.</translation>
    </message>
</context>
<context>
    <name>dextra::DesignWorkspace</name>
    <message>
        <source>Dextra designs (*.json);;All files (*)</source>
        <translation>Dextra-Entwürfe (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>x %1  y %2</source>
        <translation>x %1  y %2</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Stroke</source>
        <translation>Hub</translation>
    </message>
    <message>
        <source>Apply selected result</source>
        <translation>Ausgewähltes Ergebnis übernehmen</translation>
    </message>
    <message>
        <source>Optimisation results</source>
        <translation>Optimierungsergebnisse</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Vergleich</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <source>New design (the built hand, Table III)</source>
        <translation>Neuer Entwurf (die gebaute Hand, Tabelle III)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <source>Trajectory CSV…</source>
        <translation>Trajektorie als CSV…</translation>
    </message>
    <message>
        <source>Export trajectory</source>
        <translation>Trajektorie exportieren</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Sweep CSV…</source>
        <translation>Sweep als CSV…</translation>
    </message>
    <message>
        <source>Export sweep</source>
        <translation>Sweep exportieren</translation>
    </message>
    <message>
        <source>Firmware header…</source>
        <translation>Firmware-Header…</translation>
    </message>
    <message>
        <source>Export firmware header</source>
        <translation>Firmware-Header exportieren</translation>
    </message>
    <message>
        <source>C header (*.h)</source>
        <translation>C-Header (*.h)</translation>
    </message>
    <message>
        <source>Canvas as PNG…</source>
        <translation>Zeichenfläche als PNG…</translation>
    </message>
    <message>
        <source>Export canvas</source>
        <translation>Zeichenfläche exportieren</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <source>Canvas as SVG…</source>
        <translation>Zeichenfläche als SVG…</translation>
    </message>
    <message>
        <source>SVG image (*.svg)</source>
        <translation>SVG-Bild (*.svg)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>Wieder&amp;herstellen</translation>
    </message>
    <message>
        <source>&amp;Pin as reference</source>
        <translation>Als Referenz &amp;festhalten</translation>
    </message>
    <message>
        <source>Pin the current design as the reference to compare against</source>
        <translation>Den aktuellen Entwurf als Vergleichsreferenz festhalten</translation>
    </message>
    <message>
        <source>&amp;Clear reference</source>
        <translation>Referenz &amp;entfernen</translation>
    </message>
    <message>
        <source>&amp;Design</source>
        <translation>&amp;Entwurf</translation>
    </message>
    <message>
        <source>&amp;Optimise…</source>
        <translation>&amp;Optimieren…</translation>
    </message>
    <message>
        <source>Optimise R_A, R_B, H, L on a worker thread</source>
        <translation>R_A, R_B, H, L in einem Hintergrund-Thread optimieren</translation>
    </message>
    <message>
        <source>Use the optimal &amp;start angle</source>
        <translation>Optimalen &amp;Startwinkel verwenden</translation>
    </message>
    <message>
        <source>Use the optimal start angle</source>
        <translation>Optimalen Startwinkel verwenden</translation>
    </message>
    <message>
        <source>&amp;Play stroke</source>
        <translation>Hub &amp;abspielen</translation>
    </message>
    <message>
        <source>&amp;Fit to view</source>
        <translation>An Ansicht an&amp;passen</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <source>&amp;Angles in</source>
        <translation>&amp;Winkel in</translation>
    </message>
    <message>
        <source>&amp;Degrees</source>
        <translation>&amp;Grad</translation>
    </message>
    <message>
        <source>&amp;Radians</source>
        <translation>&amp;Radiant</translation>
    </message>
    <message>
        <source>%1 · J %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7</source>
        <translation>%1 · J %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7</translation>
    </message>
    <message>
        <source> · cancelled</source>
        <translation> · abgebrochen</translation>
    </message>
    <message>
        <source> · no feasible design</source>
        <translation> · kein zulässiger Entwurf</translation>
    </message>
    <message>
        <source>Optimise design (%1)</source>
        <translation>Entwurf optimieren (%1)</translation>
    </message>
    <message>
        <source>Cannot open design</source>
        <translation>Entwurf kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>%1

%2</source>
        <translation>%1

%2</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <source>Open design</source>
        <translation>Entwurf öffnen</translation>
    </message>
    <message>
        <source>Cannot save design</source>
        <translation>Entwurf kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Save design</source>
        <translation>Entwurf speichern</translation>
    </message>
    <message>
        <source>The design has unsaved changes. Save them?</source>
        <translation>Der Entwurf enthält ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>cos φ0 %1</source>
        <translation>cos φ0 %1</translation>
    </message>
    <message>
        <source>Δθ_A %1</source>
        <translation>Δθ_A %1</translation>
    </message>
    <message>
        <source>J %1</source>
        <translation>J %1</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>No feasible stroke to export: %1</source>
        <translation>Kein realisierbarer Hub zum Exportieren: %1</translation>
    </message>
    <message>
        <source>Cannot write %1.</source>
        <translation>%1 kann nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>cos φ plot (Fig. 5)</source>
        <translation>cos-φ-Diagramm (Abb. 5)</translation>
    </message>
    <message>
        <source>J plot</source>
        <translation>J-Diagramm</translation>
    </message>
    <message>
        <source>Δθ_A plot</source>
        <translation>Δθ_A-Diagramm</translation>
    </message>
    <message>
        <source>%1 as PNG…</source>
        <translation>%1 als PNG…</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>Diagramm exportieren</translation>
    </message>
    <message>
        <source>%1 as SVG…</source>
        <translation>%1 als SVG…</translation>
    </message>
    <message>
        <source>Table III (built-in)</source>
        <translation>Tabelle III (eingebaut)</translation>
    </message>
    <message>
        <source>PNG size</source>
        <translation>PNG-Größe</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Tension</source>
        <translation>Zugkraft</translation>
    </message>
    <message>
        <source>Tolerances</source>
        <translation>Toleranzen</translation>
    </message>
    <message>
        <source>Design map</source>
        <translation>Entwurfskarte</translation>
    </message>
    <message>
        <source>%1 · %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7</source>
        <translation>%1 · %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7</translation>
    </message>
</context>
<context>
    <name>dextra::HandConnection</name>
    <message>
        <source>%1: no answer from the bus thread</source>
        <translation>%1: keine Antwort vom Bus-Thread</translation>
    </message>
</context>
<context>
    <name>dextra::HealthPanel</name>
    <message>
        <source>temperature</source>
        <translation>Temperatur</translation>
    </message>
    <message>
        <source>voltage</source>
        <translation>Spannung</translation>
    </message>
    <message>
        <source>stall</source>
        <translation>Blockierung</translation>
    </message>
    <message>
        <source>status bits</source>
        <translation>Statusbits</translation>
    </message>
    <message>
        <source>no reply</source>
        <translation>keine Antwort</translation>
    </message>
    <message>
        <source>protection acted</source>
        <translation>Schutz hat eingegriffen</translation>
    </message>
    <message>
        <source>%1 (acknowledged)</source>
        <translation>%1 (quittiert)</translation>
    </message>
    <message>
        <source>%1 (over, not acknowledged)</source>
        <translation>%1 (vorbei, nicht quittiert)</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>Temperatur</translation>
    </message>
    <message>
        <source>°C</source>
        <translation>°C</translation>
    </message>
    <message>
        <source>Supply voltage</source>
        <translation>Versorgungsspannung</translation>
    </message>
    <message>
        <source>V</source>
        <translation>V</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Last</translation>
    </message>
    <message>
        <source>% of stall</source>
        <translation>% des Blockiermoments</translation>
    </message>
    <message>
        <source>Current</source>
        <translation>Strom</translation>
    </message>
    <message>
        <source>A</source>
        <translation>A</translation>
    </message>
    <message>
        <source>min (0 = now)</source>
        <translation>min (0 = jetzt)</translation>
    </message>
    <message>
        <source>servo</source>
        <translation>Servo</translation>
    </message>
    <message>
        <source>No samples yet: connect to the hand.</source>
        <translation>Noch keine Messwerte: mit der Hand verbinden.</translation>
    </message>
    <message>
        <source>alarm</source>
        <translation>Alarm</translation>
    </message>
    <message>
        <source>protection</source>
        <translation>Schutz</translation>
    </message>
    <message>
        <source>Servo</source>
        <translation>Servo</translation>
    </message>
    <message>
        <source>Alarm</source>
        <translation>Alarm</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>What</source>
        <translation>Was</translation>
    </message>
    <message>
        <source>Acknowledge</source>
        <translation>Quittieren</translation>
    </message>
    <message>
        <source>Acknowledge all</source>
        <translation>Alle quittieren</translation>
    </message>
    <message>
        <source>No alarms.</source>
        <translation>Keine Alarme.</translation>
    </message>
    <message>
        <source>Protection on</source>
        <translation>Schutz ein</translation>
    </message>
    <message>
        <source>After a sustained stall or over the temperature limit, drop the servo to the holding torque or switch its torque off, and say why. Also holds a finger pushing on the palm.</source>
        <translation>Nach anhaltender Blockierung oder über der Temperaturgrenze den Servo auf das Haltemoment zurücknehmen oder sein Drehmoment abschalten und den Grund nennen. Hält auch einen Finger, der auf die Handfläche drückt.</translation>
    </message>
    <message>
        <source>hold at the holding torque</source>
        <translation>mit dem Haltemoment halten</translation>
    </message>
    <message>
        <source>switch torque off</source>
        <translation>Drehmoment abschalten</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source> °C</source>
        <translation> °C</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <source>Protection and alarms</source>
        <translation>Schutz und Alarme</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <source>Stall longer than</source>
        <translation>Blockierung länger als</translation>
    </message>
    <message>
        <source>Temperature limit</source>
        <translation>Temperaturgrenze</translation>
    </message>
    <message>
        <source>Holding torque</source>
        <translation>Haltemoment</translation>
    </message>
    <message>
        <source>Alarm from</source>
        <translation>Alarm ab</translation>
    </message>
    <message>
        <source>Voltage alarm below</source>
        <translation>Spannungsalarm unter</translation>
    </message>
    <message>
        <source>Voltage alarm above</source>
        <translation>Spannungsalarm über</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Nicht übernommen: %1</translation>
    </message>
    <message>
        <source>ID %1</source>
        <translation>ID %1</translation>
    </message>
    <message>
        <source>acknowledged</source>
        <translation>quittiert</translation>
    </message>
    <message>
        <source>active</source>
        <translation>aktiv</translation>
    </message>
    <message>
        <source>over</source>
        <translation>vorbei</translation>
    </message>
    <message numerus="yes">
        <source>%n alarm(s), %1 not acknowledged.</source>
        <translation>
            <numerusform>%n Alarm, %1 nicht quittiert.</numerusform>
            <numerusform>%n Alarme, %1 nicht quittiert.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dextra::Language</name>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
</context>
<context>
    <name>dextra::LatencyHistogram</name>
    <message>
        <source>throws</source>
        <translation>Würfe</translation>
    </message>
    <message>
        <source>Latency: prediction → hand at target (ms)</source>
        <translation>Latenz: Vorhersage → Hand am Ziel (ms)</translation>
    </message>
    <message>
        <source>≥%1</source>
        <translation>≥%1</translation>
    </message>
</context>
<context>
    <name>dextra::MainWindow</name>
    <message>
        <source>Design</source>
        <translation>Entwurf</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>The language changes when Dextra Studio starts again.</source>
        <translation>Die Sprache wechselt beim nächsten Start von Dextra Studio.</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Dextra Studio</source>
        <translation>Ü&amp;ber Dextra Studio</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Hauptwerkzeugleiste</translation>
    </message>
    <message>
        <source>%1[*] — Dextra Studio</source>
        <translation>%1[*] — Dextra Studio</translation>
    </message>
    <message>
        <source>Control</source>
        <translation>Steuerung</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Spiel</translation>
    </message>
    <message>
        <source>Calibrate motors</source>
        <translation>Motoren kalibrieren</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>Aufzeichnungen</translation>
    </message>
    <message>
        <source>Open r&amp;ecording…</source>
        <translation>Auf&amp;zeichnung öffnen…</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Connect to the port chosen in the Control workspace, or disconnect</source>
        <translation>Mit dem im Arbeitsbereich Steuerung gewählten Anschluss verbinden oder trennen</translation>
    </message>
    <message>
        <source>Hand: %1 (%2)</source>
        <translation>Hand: %1 (%2)</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>Hand: not connected</source>
        <translation>Hand: nicht verbunden</translation>
    </message>
    <message>
        <source>ID %1, %2</source>
        <translation>ID %1, %2</translation>
    </message>
    <message>
        <source>Apply suggested calibration</source>
        <translation>Vorgeschlagene Kalibrierung anwenden</translation>
    </message>
</context>
<context>
    <name>dextra::OptimizeDialog</name>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Cancel run</source>
        <translation>Lauf abbrechen</translation>
    </message>
    <message>
        <source>Optimise design</source>
        <translation>Entwurf optimieren</translation>
    </message>
    <message>
        <source>Parameters that vary</source>
        <translation>Variierte Parameter</translation>
    </message>
    <message>
        <source>lower bound</source>
        <translation>untere Grenze</translation>
    </message>
    <message>
        <source>upper bound</source>
        <translation>obere Grenze</translation>
    </message>
    <message>
        <source>Bounds around the current design</source>
        <translation>Grenzen um den aktuellen Entwurf</translation>
    </message>
    <message>
        <source>Constraints along the optimal stroke</source>
        <translation>Nebenbedingungen entlang des optimalen Hubs</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>cos φ at least</source>
        <translation>cos φ mindestens</translation>
    </message>
    <message>
        <source>Δθ_A at most</source>
        <translation>Δθ_A höchstens</translation>
    </message>
    <message>
        <source>Tip–pulley clearance at least</source>
        <translation>Abstand Spitze–Rolle mindestens</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <source>NLopt algorithm</source>
        <translation>NLopt-Algorithmus</translation>
    </message>
    <message>
        <source>Max evaluations</source>
        <translation>Max. Auswertungen</translation>
    </message>
    <message>
        <source>Start-angle grid per evaluation</source>
        <translation>Startwinkel-Raster je Auswertung</translation>
    </message>
    <message>
        <source>Evaluation %1 of %2, no feasible design yet</source>
        <translation>Auswertung %1 von %2, noch kein zulässiger Entwurf</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Wird gestartet…</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <source>Not run: %1</source>
        <translation>Nicht gestartet: %1</translation>
    </message>
    <message>
        <source>Cancelled after %1 evaluations. %2</source>
        <translation>Nach %1 Auswertungen abgebrochen. %2</translation>
    </message>
    <message>
        <source>No design met every constraint (%1 evaluations). %2</source>
        <translation>Kein Entwurf erfüllte alle Nebenbedingungen (%1 Auswertungen). %2</translation>
    </message>
    <message>
        <source>J %1</source>
        <translation>J %1</translation>
    </message>
    <message>
        <source>stroke time %1</source>
        <translation>Hubzeit %1</translation>
    </message>
    <message>
        <source>force margin %1</source>
        <translation>Kraftreserve %1</translation>
    </message>
    <message>
        <source>footprint %1 cm²</source>
        <translation>Grundfläche %1 cm²</translation>
    </message>
    <message>
        <source>Trade-off…</source>
        <translation>Zielkonflikt…</translation>
    </message>
    <message>
        <source>Cost J (the paper)</source>
        <translation>Kosten J (das Paper)</translation>
    </message>
    <message>
        <source>Stroke time (shortest)</source>
        <translation>Hubzeit (kürzeste)</translation>
    </message>
    <message>
        <source>Force margin (largest)</source>
        <translation>Kraftreserve (größte)</translation>
    </message>
    <message>
        <source>Footprint (smallest)</source>
        <translation>Grundfläche (kleinste)</translation>
    </message>
    <message>
        <source>Objective</source>
        <translation>Zielgröße</translation>
    </message>
    <message>
        <source>The Pareto front of stroke time against force margin over these parameters</source>
        <translation>Die Pareto-Front von Hubzeit gegen Kraftreserve über diese Parameter</translation>
    </message>
    <message>
        <source>Evaluation %1 of %2, best %3</source>
        <translation>Auswertung %1 von %2, beste %3</translation>
    </message>
    <message>
        <source>Done: %1 → %2 in %3 evaluations. %4</source>
        <translation>Fertig: %1 → %2 in %3 Auswertungen. %4</translation>
    </message>
    <message>
        <source>worst-print stroke time %1</source>
        <translation>Hubzeit des schlechtesten Drucks %1</translation>
    </message>
    <message>
        <source>Stroke time of the worst print, ±0.2 mm (shortest)</source>
        <translation>Hubzeit des schlechtesten Drucks, ±0,2 mm (kürzeste)</translation>
    </message>
</context>
<context>
    <name>dextra::ParameterPanel</name>
    <message>
        <source>R_A</source>
        <translation>R_A</translation>
    </message>
    <message>
        <source>R_B</source>
        <translation>R_B</translation>
    </message>
    <message>
        <source>H</source>
        <translation>H</translation>
    </message>
    <message>
        <source>L</source>
        <translation>L</translation>
    </message>
    <message>
        <source>θ_A0</source>
        <translation>θ_A0</translation>
    </message>
    <message>
        <source>target pull ΔL</source>
        <translation>Ziel-Zug ΔL</translation>
    </message>
    <message>
        <source>γ</source>
        <translation>γ</translation>
    </message>
    <message>
        <source>θ_min</source>
        <translation>θ_min</translation>
    </message>
    <message>
        <source>θ_max</source>
        <translation>θ_max</translation>
    </message>
    <message>
        <source>max stroke</source>
        <translation>max. Hub</translation>
    </message>
    <message>
        <source>min clearance</source>
        <translation>min. Abstand</translation>
    </message>
    <message>
        <source>step δθ_A</source>
        <translation>Schritt δθ_A</translation>
    </message>
    <message>
        <source>optimum</source>
        <translation>Optimum</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>exact (closed form)</source>
        <translation>exakt (geschlossene Form)</translation>
    </message>
    <message>
        <source>paper (stepwise, Eq. 9)</source>
        <translation>Paper (schrittweise, Gl. 9)</translation>
    </message>
    <message>
        <source>Follow the sweep&apos;s optimal start angle; untick (or drag the lever) to choose it</source>
        <translation>Dem optimalen Startwinkel des Sweeps folgen; abwählen (oder den Hebel ziehen), um ihn selbst zu wählen</translation>
    </message>
    <message>
        <source>Mechanism</source>
        <translation>Mechanismus</translation>
    </message>
    <message>
        <source>Lever R_A</source>
        <translation>Hebel R_A</translation>
    </message>
    <message>
        <source>Pulley R_B</source>
        <translation>Umlenkrolle R_B</translation>
    </message>
    <message>
        <source>Pulley height H</source>
        <translation>Rollenhöhe H</translation>
    </message>
    <message>
        <source>Pulley offset L</source>
        <translation>Rollenversatz L</translation>
    </message>
    <message>
        <source>Start angle θ_A0</source>
        <translation>Startwinkel θ_A0</translation>
    </message>
    <message>
        <source>Optimisation</source>
        <translation>Optimierung</translation>
    </message>
    <message>
        <source>Target pull ΔL</source>
        <translation>Ziel-Zug ΔL</translation>
    </message>
    <message>
        <source>Weight γ</source>
        <translation>Gewicht γ</translation>
    </message>
    <message>
        <source>Candidates k</source>
        <translation>Kandidaten k</translation>
    </message>
    <message>
        <source>Range θ_min</source>
        <translation>Bereich θ_min</translation>
    </message>
    <message>
        <source>Range θ_max</source>
        <translation>Bereich θ_max</translation>
    </message>
    <message>
        <source>Max stroke</source>
        <translation>Max. Hub</translation>
    </message>
    <message>
        <source>Min clearance</source>
        <translation>Min. Abstand</translation>
    </message>
    <message>
        <source>Solver</source>
        <translation>Löser</translation>
    </message>
    <message>
        <source>Paper step δθ_A</source>
        <translation>Paper-Schritt δθ_A</translation>
    </message>
    <message>
        <source>Stroke (from the core)</source>
        <translation>Hub (aus dem Kern)</translation>
    </message>
    <message>
        <source>Change candidates</source>
        <translation>Kandidaten ändern</translation>
    </message>
    <message>
        <source>Change solver</source>
        <translation>Löser ändern</translation>
    </message>
    <message>
        <source>Use the optimal start angle</source>
        <translation>Optimalen Startwinkel verwenden</translation>
    </message>
    <message>
        <source>Choose the start angle</source>
        <translation>Startwinkel selbst wählen</translation>
    </message>
    <message>
        <source>paper method − exact: Δθ_A %1</source>
        <translation>Paper-Verfahren − exakt: Δθ_A %1</translation>
    </message>
    <message>
        <source>full sweep running… (showing a quick exact preview)</source>
        <translation>vollständiger Sweep läuft… (schnelle exakte Vorschau wird angezeigt)</translation>
    </message>
    <message>
        <source>Change %1</source>
        <translation>%1 ändern</translation>
    </message>
    <message>
        <source>θ_A0 %1 · Δθ_A %2
cos φ0 %3 · cos φ end %4 · min %5
J %6 · pulled %7
min clearance %8 · stroke time %9</source>
        <translation>θ_A0 %1 · Δθ_A %2
cos φ0 %3 · cos φ Ende %4 · min %5
J %6 · gezogen %7
min. Abstand %8 · Hubzeit %9</translation>
    </message>
    <message>
        <source>%1: %2 refused, the value must be within %3 … %4; it stays %5.</source>
        <translation>%1: %2 abgelehnt, der Wert muss zwischen %3 … %4 liegen; er bleibt %5.</translation>
    </message>
    <message>
        <source>Servo and finger load</source>
        <translation>Servo und Fingerlast</translation>
    </message>
    <message>
        <source>custom</source>
        <translation>eigenes</translation>
    </message>
    <message>
        <source> V</source>
        <translation> V</translation>
    </message>
    <message>
        <source>one finger (the paper&apos;s measurement)</source>
        <translation>ein Finger (Messung des Papers)</translation>
    </message>
    <message>
        <source>motor 1: index + middle</source>
        <translation>Motor 1: Zeige- + Mittelfinger</translation>
    </message>
    <message>
        <source>motor 2: ring + little + thumb</source>
        <translation>Motor 2: Ring- + kleiner Finger + Daumen</translation>
    </message>
    <message>
        <source>The fingers this motor pulls against: their return-tendon preload, stiffness and mass</source>
        <translation>Die Finger, gegen die dieser Motor zieht: Vorspannung und Steifigkeit ihrer Rückstellsehnen und ihre Masse</translation>
    </message>
    <message>
        <source>Capstan friction μ of the tendon over the pulley: the motor pulls e^(μ·wrap) times the fingers&apos; tension</source>
        <translation>Seilreibung μ der Sehne über der Umlenkrolle: der Motor zieht das e^(μ·Umschlingung)-fache der Fingerzugkraft</translation>
    </message>
    <message>
        <source>Servo</source>
        <translation>Servomotor</translation>
    </message>
    <message>
        <source>Supply</source>
        <translation>Versorgung</translation>
    </message>
    <message>
        <source>Fingers</source>
        <translation>Finger</translation>
    </message>
    <message>
        <source>Friction μ</source>
        <translation>Reibung μ</translation>
    </message>
    <message>
        <source>Change servo</source>
        <translation>Servo ändern</translation>
    </message>
    <message>
        <source>Change supply voltage</source>
        <translation>Versorgungsspannung ändern</translation>
    </message>
    <message>
        <source>Change finger load</source>
        <translation>Fingerlast ändern</translation>
    </message>
    <message>
        <source>Change friction</source>
        <translation>Reibung ändern</translation>
    </message>
    <message numerus="yes">
        <source>from the design file (%n finger(s))</source>
        <translation>
            <numerusform>aus der Entwurfsdatei (%n Finger)</numerusform>
            <numerusform>aus der Entwurfsdatei (%n Finger)</numerusform>
        </translation>
    </message>
    <message>
        <source>load: stroke %1 · flexion %2
force margin %3 · %4</source>
        <translation>Last: Hub %1 · Beugung %2
Kraftreserve %3 · %4</translation>
    </message>
    <message>
        <source>closes</source>
        <translation>schließt</translation>
    </message>
    <message>
        <source>does not close: stalls at Δθ_A %1</source>
        <translation>schließt nicht: bleibt bei Δθ_A %1 stehen</translation>
    </message>
    <message>
        <source>does not close: margin below 1</source>
        <translation>schließt nicht: Reserve unter 1</translation>
    </message>
</context>
<context>
    <name>dextra::ParetoView</name>
    <message>
        <source>Trace front</source>
        <translation>Front berechnen</translation>
    </message>
    <message>
        <source>Cancel run</source>
        <translation>Lauf abbrechen</translation>
    </message>
    <message>
        <source>Apply previewed design</source>
        <translation>Vorschau-Entwurf übernehmen</translation>
    </message>
    <message>
        <source>Trade-off: stroke time against force margin</source>
        <translation>Zielkonflikt: Hubzeit gegen Kraftreserve</translation>
    </message>
    <message>
        <source>Pareto front</source>
        <translation>Pareto-Front</translation>
    </message>
    <message>
        <source>Stroke time (ms)</source>
        <translation>Hubzeit (ms)</translation>
    </message>
    <message>
        <source>Force margin min (available / required tension)</source>
        <translation>Kraftreserve min. (verfügbare / benötigte Sehnenkraft)</translation>
    </message>
    <message>
        <source>Designs on the front</source>
        <translation>Entwürfe auf der Front</translation>
    </message>
    <message>
        <source>Previewed</source>
        <translation>Vorschau</translation>
    </message>
    <message>
        <source>Current design</source>
        <translation>Aktueller Entwurf</translation>
    </message>
    <message>
        <source>Trace the front to see how much faster a stroke gets for each bit of force margin given up.</source>
        <translation>Berechnen Sie die Front, um zu sehen, wie viel schneller ein Hub für jedes Stück aufgegebener Kraftreserve wird.</translation>
    </message>
    <message>
        <source>Optimisations along the front, its two ends included</source>
        <translation>Optimierungen entlang der Front, beide Enden eingeschlossen</translation>
    </message>
    <message>
        <source>Click a point of the front to preview its design on the canvas.</source>
        <translation>Klicken Sie auf einen Punkt der Front, um seinen Entwurf auf der Zeichenfläche vorzuschauen.</translation>
    </message>
    <message>
        <source>Points on the front</source>
        <translation>Punkte auf der Front</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Wird gestartet…</translation>
    </message>
    <message>
        <source>Optimisation %1 of %2, %3 designs so far</source>
        <translation>Optimierung %1 von %2, bisher %3 Entwürfe</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Wird abgebrochen…</translation>
    </message>
    <message>
        <source>Not run: %1</source>
        <translation>Nicht gestartet: %1</translation>
    </message>
    <message>
        <source>No front: %1</source>
        <translation>Keine Front: %1</translation>
    </message>
    <message>
        <source>No front.</source>
        <translation>Keine Front.</translation>
    </message>
    <message>
        <source>Previewed: stroke time %1, force margin %2, J %3 · R_A %4 · R_B %5 · H %6 · L %7</source>
        <translation>Vorschau: Hubzeit %1, Kraftreserve %2, J %3 · R_A %4 · R_B %5 · H %6 · L %7</translation>
    </message>
    <message>
        <source>Apply Pareto design (%1, margin %2)</source>
        <translation>Pareto-Entwurf übernehmen (%1, Reserve %2)</translation>
    </message>
</context>
<context>
    <name>dextra::PartsExport</name>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>Parts as OpenSCAD…</source>
        <translation>Teile als OpenSCAD…</translation>
    </message>
    <message>
        <source>Export parts</source>
        <translation>Teile exportieren</translation>
    </message>
    <message>
        <source>OpenSCAD (*.scad)</source>
        <translation>OpenSCAD (*.scad)</translation>
    </message>
    <message>
        <source>Parts as STL…</source>
        <translation>Teile als STL…</translation>
    </message>
    <message>
        <source>STL (*.stl)</source>
        <translation>STL (*.stl)</translation>
    </message>
    <message>
        <source>Parts as DXF…</source>
        <translation>Teile als DXF…</translation>
    </message>
    <message>
        <source>DXF (*.dxf)</source>
        <translation>DXF (*.dxf)</translation>
    </message>
    <message>
        <source>Parts as SVG (true scale)…</source>
        <translation>Teile als SVG (maßstabsgetreu)…</translation>
    </message>
    <message>
        <source>SVG image (*.svg)</source>
        <translation>SVG-Bild (*.svg)</translation>
    </message>
    <message>
        <source>Parts preview…</source>
        <translation>Teilevorschau…</translation>
    </message>
    <message>
        <source>MuJoCo model (MJCF)…</source>
        <translation>MuJoCo-Modell (MJCF)…</translation>
    </message>
    <message>
        <source>Export MuJoCo model</source>
        <translation>MuJoCo-Modell exportieren</translation>
    </message>
    <message>
        <source>MJCF (*.xml)</source>
        <translation>MJCF (*.xml)</translation>
    </message>
    <message>
        <source>URDF robot model…</source>
        <translation>URDF-Robotermodell…</translation>
    </message>
    <message>
        <source>Export URDF</source>
        <translation>URDF exportieren</translation>
    </message>
    <message>
        <source>URDF (*.urdf)</source>
        <translation>URDF (*.urdf)</translation>
    </message>
    <message>
        <source>ros2_control fragment…</source>
        <translation>ros2_control-Fragment…</translation>
    </message>
    <message>
        <source>Export ros2_control</source>
        <translation>ros2_control exportieren</translation>
    </message>
    <message>
        <source>xacro (*.xacro)</source>
        <translation>xacro (*.xacro)</translation>
    </message>
    <message>
        <source>LeRobot calibration…</source>
        <translation>LeRobot-Kalibrierung…</translation>
    </message>
    <message>
        <source>Export LeRobot calibration</source>
        <translation>LeRobot-Kalibrierung exportieren</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>unknown format %1</source>
        <translation>unbekanntes Format %1</translation>
    </message>
    <message>
        <source>No feasible stroke to export: %1</source>
        <translation>Kein realisierbarer Hub zum Exportieren: %1</translation>
    </message>
    <message>
        <source>Rendering the parts with OpenSCAD…</source>
        <translation>Teile werden mit OpenSCAD gerendert…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Parts preview</source>
        <translation>Teilevorschau</translation>
    </message>
</context>
<context>
    <name>dextra::PartsPreview</name>
    <message>
        <source>Plate with pulley guide and lever, %1 mm wide</source>
        <translation>Platte mit Seilführung und Hebel, %1 mm breit</translation>
    </message>
</context>
<context>
    <name>dextra::PlayWorkspace</name>
    <message>
        <source>R</source>
        <comment>rock, one letter</comment>
        <translation>R</translation>
    </message>
    <message>
        <source>P</source>
        <comment>paper, one letter</comment>
        <translation>P</translation>
    </message>
    <message>
        <source>S</source>
        <comment>scissors, one letter</comment>
        <translation>S</translation>
    </message>
    <message>
        <source>rock</source>
        <translation>Stein</translation>
    </message>
    <message>
        <source>paper</source>
        <translation>Papier</translation>
    </message>
    <message>
        <source>scissors</source>
        <translation>Schere</translation>
    </message>
    <message>
        <source>hand wins</source>
        <translation>Hand gewinnt</translation>
    </message>
    <message>
        <source>tie</source>
        <translation>Unentschieden</translation>
    </message>
    <message>
        <source>you win</source>
        <translation>du gewinnst</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
    <message>
        <source>You (detected)</source>
        <translation>Du (erkannt)</translation>
    </message>
    <message>
        <source>Vote</source>
        <translation>Abstimmung</translation>
    </message>
    <message>
        <source>Hand</source>
        <translation>Hand</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Spiel</translation>
    </message>
    <message>
        <source>Tie or beat (paper)</source>
        <translation>Unentschieden oder Sieg (wie im Paper)</translation>
    </message>
    <message>
        <source>Always beat</source>
        <translation>Immer gewinnen</translation>
    </message>
    <message>
        <source>Always tie</source>
        <translation>Immer unentschieden</translation>
    </message>
    <message>
        <source>Random (fair)</source>
        <translation>Zufällig (fair)</translation>
    </message>
    <message>
        <source>Policy</source>
        <translation>Strategie</translation>
    </message>
    <message>
        <source>Tie or beat: probability that the hand beats rather than ties</source>
        <translation>Unentschieden oder Sieg: Wahrscheinlichkeit, dass die Hand gewinnt statt unentschieden zu spielen</translation>
    </message>
    <message>
        <source>P(beat)</source>
        <translation>P(Sieg)</translation>
    </message>
    <message>
        <source>Vote window</source>
        <translation>Abstimmungsfenster</translation>
    </message>
    <message>
        <source>Plurality (ties: newest)</source>
        <translation>Relative Mehrheit (Gleichstand: neueste)</translation>
    </message>
    <message>
        <source>Absolute (more than half)</source>
        <translation>Absolute Mehrheit (mehr als die Hälfte)</translation>
    </message>
    <message>
        <source>Majority</source>
        <translation>Mehrheit</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Hold-off</source>
        <translation>Sperrzeit</translation>
    </message>
    <message>
        <source>Min. confidence</source>
        <translation>Min. Konfidenz</translation>
    </message>
    <message>
        <source>New game</source>
        <translation>Neues Spiel</translation>
    </message>
    <message>
        <source>Predictions</source>
        <translation>Vorhersagen</translation>
    </message>
    <message>
        <source>Keys R / P / S play by hand.</source>
        <translation>Mit den Tasten R / P / S von Hand spielen.</translation>
    </message>
    <message>
        <source>Listen</source>
        <translation>Empfangen</translation>
    </message>
    <message>
        <source>UDP port</source>
        <translation>UDP-Port</translation>
    </message>
    <message>
        <source>Replay log…</source>
        <translation>Protokoll wiedergeben…</translation>
    </message>
    <message>
        <source>Replay a prediction log</source>
        <translation>Ein Vorhersageprotokoll wiedergeben</translation>
    </message>
    <message>
        <source>Prediction logs (*.log *.txt);;All files (*)</source>
        <translation>Vorhersageprotokolle (*.log *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Simulated hand</source>
        <translation>Simulierte Hand</translation>
    </message>
    <message>
        <source>Servo bus</source>
        <translation>Servo-Bus</translation>
    </message>
    <message>
        <source>Gesture firmware (ESP32)</source>
        <translation>Gesten-Firmware (ESP32)</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>Ausgabe</translation>
    </message>
    <message>
        <source>/dev/ttyACM0</source>
        <translation>/dev/ttyACM0</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Anschluss</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Log latency to CSV…</source>
        <translation>Latenz in CSV protokollieren…</translation>
    </message>
    <message>
        <source>One line per throw, written as it happens</source>
        <translation>Eine Zeile pro Wurf, sofort geschrieben</translation>
    </message>
    <message>
        <source>Latency log</source>
        <translation>Latenzprotokoll</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>no file chosen</source>
        <translation>keine Datei gewählt</translation>
    </message>
    <message>
        <source>Exhibition mode</source>
        <translation>Ausstellungsmodus</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Idle after</source>
        <translation>Leerlauf nach</translation>
    </message>
    <message>
        <source>Enter the serial port of the hand first.</source>
        <translation>Zuerst die serielle Schnittstelle der Hand eingeben.</translation>
    </message>
    <message>
        <source>Show me your hand!</source>
        <translation>Zeig mir deine Hand!</translation>
    </message>
    <message>
        <source>confidence %1</source>
        <translation>Konfidenz %1</translation>
    </message>
    <message>
        <source>#%1  %2 → %3  (%4)</source>
        <translation>#%1  %2 → %3  (%4)</translation>
    </message>
    <message>
        <source>Command → at target: mean %1, p95 %2.  Total: mean %3, p95 %4</source>
        <translation>Befehl → am Ziel: Mittelwert %1, p95 %2.  Gesamt: Mittelwert %3, p95 %4</translation>
    </message>
    <message>
        <source>Hand: not connected (keys still vote).</source>
        <translation>Hand: nicht verbunden (Tasten stimmen weiterhin ab).</translation>
    </message>
    <message>
        <source>Hand: not connected — %1</source>
        <translation>Hand: nicht verbunden — %1</translation>
    </message>
    <message>
        <source>Hand: connected — %1</source>
        <translation>Hand: verbunden — %1</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>Hand: connection lost, reconnecting (torque off until it is back) — %1</source>
        <translation>Hand: Verbindung verloren, neuer Verbindungsversuch (Drehmoment aus, bis sie wiederhergestellt ist) — %1</translation>
    </message>
    <message>
        <source>%1 of %2 votes</source>
        <translation>%1 von %2 Stimmen</translation>
    </message>
    <message>
        <source>·</source>
        <translation>·</translation>
    </message>
    <message>
        <source>Hand %1 · Ties %2 · You %3</source>
        <translation>Hand %1 · Unentschieden %2 · Du %3</translation>
    </message>
    <message>
        <source>Messages %1: valid %2, malformed %3, unknown symbol %4, no hand %5; low confidence %6</source>
        <translation>Nachrichten %1: gültig %2, fehlerhaft %3, unbekanntes Symbol %4, keine Hand %5; geringe Konfidenz %6</translation>
    </message>
    <message>
        <source>Listening on UDP port %1</source>
        <translation>Empfange auf UDP-Port %1</translation>
    </message>
    <message>
        <source>Last rejected: %1</source>
        <translation>Zuletzt abgewiesen: %1</translation>
    </message>
    <message numerus="yes">
        <source>new round: %n more prediction(s) to vote</source>
        <translation>
            <numerusform>neue Runde: noch %n Vorhersage bis zur Abstimmung</numerusform>
            <numerusform>neue Runde: noch %n Vorhersagen bis zur Abstimmung</numerusform>
        </translation>
    </message>
    <message>
        <source>new round</source>
        <translation>neue Runde</translation>
    </message>
    <message numerus="yes">
        <source>Prediction → command: mean %1, max %2 (%n throw(s))</source>
        <translation>
            <numerusform>Vorhersage → Befehl: Mittelwert %1, Maximum %2 (%n Wurf)</numerusform>
            <numerusform>Vorhersage → Befehl: Mittelwert %1, Maximum %2 (%n Würfe)</numerusform>
        </translation>
    </message>
    <message>
        <source>Connecting to the hand…</source>
        <translation>Verbinde mit der Hand…</translation>
    </message>
    <message>
        <source>Play has no link to the hand: it shares the window&apos;s one connection.</source>
        <translation>Spielen hat keine Verbindung zur Hand: es teilt die eine Verbindung des Fensters.</translation>
    </message>
</context>
<context>
    <name>dextra::PlotWidget</name>
    <message>
        <source>measured %1</source>
        <translation>gemessen %1</translation>
    </message>
</context>
<context>
    <name>dextra::RecordingPlot</name>
    <message>
        <source>t %1 s</source>
        <translation>t %1 s</translation>
    </message>
    <message>
        <source>%1 lost</source>
        <translation>%1 verloren</translation>
    </message>
    <message>
        <source>Δt %1 s</source>
        <translation>Δt %1 s</translation>
    </message>
    <message>
        <source>%1 Δ %2</source>
        <translation>%1 Δ %2</translation>
    </message>
    <message>
        <source>%1 Δ lost</source>
        <translation>%1 Δ verloren</translation>
    </message>
</context>
<context>
    <name>dextra::RecordingsWorkspace</name>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Export visible range…</source>
        <translation>Sichtbaren Bereich exportieren…</translation>
    </message>
    <message>
        <source>Close recording</source>
        <translation>Aufzeichnung schließen</translation>
    </message>
    <message>
        <source>Open recording…</source>
        <translation>Aufzeichnung öffnen…</translation>
    </message>
    <message>
        <source>Position (steps)</source>
        <translation>Position (Schritte)</translation>
    </message>
    <message>
        <source>Lever angle θ_A (rad)</source>
        <translation>Hebelwinkel θ_A (rad)</translation>
    </message>
    <message>
        <source>Load (0.1 % duty)</source>
        <translation>Last (0,1 % Tastgrad)</translation>
    </message>
    <message>
        <source>Flex sensor (mV)</source>
        <translation>Biegesensor (mV)</translation>
    </message>
    <message>
        <source>%1 is still loading.</source>
        <translation>%1 wird noch geladen.</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>Lade %1…</translation>
    </message>
    <message>
        <source> (cut)</source>
        <translation> (abgeschnitten)</translation>
    </message>
    <message numerus="yes">
        <source>Opened %1: %n row(s)</source>
        <translation>
            <numerusform>%1 geöffnet: %n Zeile</numerusform>
            <numerusform>%1 geöffnet: %n Zeilen</numerusform>
        </translation>
    </message>
    <message>
        <source>Open a log (Control ▸ Record or dextra-cli log) to look at it again.</source>
        <translation>Öffnen Sie ein Log (Steuerung ▸ Aufzeichnen oder dextra-cli log), um es erneut anzusehen.</translation>
    </message>
    <message>
        <source>ID %1</source>
        <translation>ID %1</translation>
    </message>
    <message>
        <source>flex 1</source>
        <translation>Biegung 1</translation>
    </message>
    <message>
        <source>flex 2</source>
        <translation>Biegung 2</translation>
    </message>
    <message numerus="yes">
        <source>%n row(s)</source>
        <translation>
            <numerusform>%n Zeile</numerusform>
            <numerusform>%n Zeilen</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 s at %2 Hz</source>
        <translation>%1 s bei %2 Hz</translation>
    </message>
    <message>
        <source>design: in the header</source>
        <translation>Design: im Kopf</translation>
    </message>
    <message>
        <source>design: none</source>
        <translation>Design: keines</translation>
    </message>
    <message>
        <source>ID %1: step_ref %2, θ_ref %3 rad, direction %4, limits %5…%6%7</source>
        <translation>ID %1: step_ref %2, θ_ref %3 rad, Richtung %4, Grenzen %5…%6%7</translation>
    </message>
    <message>
        <source> (default)</source>
        <translation> (Standard)</translation>
    </message>
    <message>
        <source>The file ends inside a row (an unplug or a crash): loaded up to the last complete row.</source>
        <translation>Die Datei endet mitten in einer Zeile (Ausstecken oder Absturz): bis zur letzten vollständigen Zeile geladen.</translation>
    </message>
    <message>
        <source>The file has no summary: the recording did not finish.</source>
        <translation>Die Datei hat keine Zusammenfassung: die Aufzeichnung wurde nicht beendet.</translation>
    </message>
    <message>
        <source>No recording is open.</source>
        <translation>Keine Aufzeichnung ist geöffnet.</translation>
    </message>
    <message numerus="yes">
        <source>Exported %n row(s) to %1</source>
        <translation>
            <numerusform>%n Zeile nach %1 exportiert</numerusform>
            <numerusform>%n Zeilen nach %1 exportiert</numerusform>
        </translation>
    </message>
    <message>
        <source>Open recording</source>
        <translation>Aufzeichnung öffnen</translation>
    </message>
    <message>
        <source>Export visible range</source>
        <translation>Sichtbaren Bereich exportieren</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>Aufzeichnung</translation>
    </message>
    <message>
        <source>time (seconds)</source>
        <translation>Zeit (Sekunden)</translation>
    </message>
    <message>
        <source>Export between cursors…</source>
        <translation>Zwischen den Cursorn exportieren…</translation>
    </message>
    <message>
        <source>Export plots as image…</source>
        <translation>Diagramme als Bild exportieren…</translation>
    </message>
    <message>
        <source>Overlay at event</source>
        <translation>Am Ereignis überlagern</translation>
    </message>
    <message>
        <source>Right-click a plot to place cursor A, again for cursor B; Escape removes them.</source>
        <translation>Rechtsklick in ein Diagramm setzt Cursor A, ein weiterer Cursor B; Esc entfernt beide.</translation>
    </message>
    <message>
        <source>Every open recording&apos;s column around each occurrence of the event, aligned at it, with the mean ± std over them (Fig. 9)</source>
        <translation>Die Spalte jeder geöffneten Aufzeichnung um jedes Auftreten des Ereignisses, daran ausgerichtet, mit Mittelwert ± Standardabweichung (Abb. 9)</translation>
    </message>
    <message>
        <source>Overlay of all open recordings:</source>
        <translation>Überlagerung aller geöffneten Aufzeichnungen:</translation>
    </message>
    <message>
        <source>no design in the header</source>
        <translation>kein Design im Kopf</translation>
    </message>
    <message>
        <source>%1 (the recording opens without them; the file is left as it is)</source>
        <translation>%1 (die Aufzeichnung wird ohne sie geöffnet; die Datei bleibt unverändert)</translation>
    </message>
    <message>
        <source>As built vs as designed (θ_A0 %1 … %2 rad):</source>
        <translation>Wie gebaut gegenüber wie entworfen (θ_A0 %1 … %2 rad):</translation>
    </message>
    <message>
        <source>ID %1: measured %2 … %3 rad (steps %4 … %5); start offset %6 rad, stroke shortfall %7 rad, over-flex used %8 rad%9</source>
        <translation>ID %1: gemessen %2 … %3 rad (Schritte %4 … %5); Startversatz %6 rad, Hubfehlbetrag %7 rad, genutzte Überbeugung %8 rad%9</translation>
    </message>
    <message>
        <source>, stalled on the palm %1 s</source>
        <translation>, an der Handfläche blockiert %1 s</translation>
    </message>
    <message>
        <source>  suggested calibration: step_ref %1, θ_ref %2 rad, limits %3…%4</source>
        <translation>  vorgeschlagene Kalibrierung: step_ref %1, θ_ref %2 rad, Grenzen %3…%4</translation>
    </message>
    <message>
        <source>  no suggested calibration: %1</source>
        <translation>  keine vorgeschlagene Kalibrierung: %1</translation>
    </message>
    <message>
        <source>As built vs as designed: %1</source>
        <translation>Wie gebaut gegenüber wie entworfen: %1</translation>
    </message>
    <message>
        <source>time since the command (seconds)</source>
        <translation>Zeit seit dem Befehl (Sekunden)</translation>
    </message>
    <message>
        <source>Flex signal, mean over the trials (0 = extended, 1 = flexed)</source>
        <translation>Biegesignal, Mittelwert über die Versuche (0 = gestreckt, 1 = gebeugt)</translation>
    </message>
    <message>
        <source>Flex signal, standard deviation over the trials</source>
        <translation>Biegesignal, Standardabweichung über die Versuche</translation>
    </message>
    <message>
        <source>flexion</source>
        <translation>Beugung</translation>
    </message>
    <message>
        <source>extension</source>
        <translation>Streckung</translation>
    </message>
    <message numerus="yes">
        <source>Speed test: %n trial(s)</source>
        <translation>
            <numerusform>Geschwindigkeitstest: %n Versuch</numerusform>
            <numerusform>Geschwindigkeitstest: %n Versuche</numerusform>
        </translation>
    </message>
    <message>
        <source>outliers: %1</source>
        <translation>Ausreißer: %1</translation>
    </message>
    <message>
        <source>received (seconds)</source>
        <translation>empfangen (Sekunden)</translation>
    </message>
    <message>
        <source>Latency (ms)</source>
        <translation>Latenz (ms)</translation>
    </message>
    <message>
        <source>Confidence (0…1)</source>
        <translation>Konfidenz (0…1)</translation>
    </message>
    <message>
        <source>to command</source>
        <translation>bis zum Befehl</translation>
    </message>
    <message>
        <source>to arrival</source>
        <translation>bis zum Ziel</translation>
    </message>
    <message>
        <source>total</source>
        <translation>gesamt</translation>
    </message>
    <message>
        <source>confidence</source>
        <translation>Konfidenz</translation>
    </message>
    <message numerus="yes">
        <source>Play latency log: %n throw(s)</source>
        <translation>
            <numerusform>Play-Latenzprotokoll: %n Wurf</numerusform>
            <numerusform>Play-Latenzprotokoll: %n Würfe</numerusform>
        </translation>
    </message>
    <message>
        <source>Place two cursors first: right-click a plot for cursor A, again for cursor B.</source>
        <translation>Zuerst zwei Cursor setzen: Rechtsklick in ein Diagramm für Cursor A, ein weiterer für Cursor B.</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1: kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>no plot is shown</source>
        <translation>kein Diagramm wird angezeigt</translation>
    </message>
    <message>
        <source>Exported the plots to %1</source>
        <translation>Diagramme nach %1 exportiert</translation>
    </message>
    <message>
        <source>Dextra logs, speed tests, latency logs (*.csv);;All files (*)</source>
        <translation>Dextra-Logs, Geschwindigkeitstests, Latenzprotokolle (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <source>mean − std</source>
        <translation>Mittelwert − Std.-Abw.</translation>
    </message>
    <message>
        <source>mean + std</source>
        <translation>Mittelwert + Std.-Abw.</translation>
    </message>
    <message>
        <source>time since the event (seconds)</source>
        <translation>Zeit seit dem Ereignis (Sekunden)</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n trace(s), mean ± std</source>
        <translation>
            <numerusform>%1: %n Verlauf, Mittelwert ± Std.-Abw.</numerusform>
            <numerusform>%1: %n Verläufe, Mittelwert ± Std.-Abw.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Overlaid %n occurrence(s) of %1</source>
        <translation>
            <numerusform>%n Auftreten von %1 überlagert</numerusform>
            <numerusform>%n Auftreten von %1 überlagert</numerusform>
        </translation>
    </message>
    <message>
        <source>The annotations file could not be read, so it is not overwritten: %1</source>
        <translation>Die Anmerkungsdatei konnte nicht gelesen werden und wird daher nicht überschrieben: %1</translation>
    </message>
    <message>
        <source>annotation: %1 characters, at most %2</source>
        <translation>Anmerkung: %1 Zeichen, höchstens %2</translation>
    </message>
    <message>
        <source>Annotations saved to %1</source>
        <translation>Anmerkungen in %1 gespeichert</translation>
    </message>
    <message>
        <source>Edit annotation</source>
        <translation>Anmerkung bearbeiten</translation>
    </message>
    <message>
        <source>Add annotation</source>
        <translation>Anmerkung hinzufügen</translation>
    </message>
    <message>
        <source>Note at %1 s (empty removes it):</source>
        <translation>Notiz bei %1 s (leer entfernt sie):</translation>
    </message>
    <message>
        <source>Note at %1 s:</source>
        <translation>Notiz bei %1 s:</translation>
    </message>
    <message>
        <source>Export between cursors</source>
        <translation>Zwischen den Cursorn exportieren</translation>
    </message>
    <message>
        <source>Export plots as image</source>
        <translation>Diagramme als Bild exportieren</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg)</translation>
    </message>
    <message>
        <source>Show on design</source>
        <translation>Im Entwurf zeigen</translation>
    </message>
    <message>
        <source>Clear from design</source>
        <translation>Aus dem Entwurf entfernen</translation>
    </message>
    <message>
        <source>Apply suggested calibration…</source>
        <translation>Vorgeschlagene Kalibrierung anwenden…</translation>
    </message>
    <message>
        <source>Draw each motor&apos;s measured lever range on the Design workspace&apos;s cos φ plot and canvas, beside the designed stroke</source>
        <translation>Den gemessenen Hebelbereich jedes Motors im cos-φ-Diagramm und auf der Zeichenfläche des Entwurfs-Arbeitsbereichs neben dem entworfenen Hub zeichnen</translation>
    </message>
    <message>
        <source>The step_ref/θ_ref and soft limits that make this recording&apos;s measured motion match the open design, applied to the design as one undoable edit</source>
        <translation>step_ref/θ_ref und Software-Grenzen, mit denen die gemessene Bewegung dieser Aufzeichnung zum geöffneten Entwurf passt, als ein rückgängig machbarer Schritt auf den Entwurf angewendet</translation>
    </message>
    <message>
        <source>still being computed</source>
        <translation>wird noch berechnet</translation>
    </message>
    <message>
        <source>not a log</source>
        <translation>kein Log</translation>
    </message>
    <message>
        <source>  flex sensor (%1, monotone fit of %2 samples): %3 … %4 mV; finger moves from %5 mm of pull, fully flexed at %6 mm (designed ΔL %7 mm): slack %8 mm, stretch %9 mm</source>
        <translation>  Biegesensor (%1, monotone Anpassung an %2 Messwerte): %3 … %4 mV; der Finger bewegt sich ab %5 mm Zug, voll gebeugt bei %6 mm (entworfen ΔL %7 mm): Spiel %8 mm, Dehnung %9 mm</translation>
    </message>
    <message>
        <source>  no flex fit: %1</source>
        <translation>  keine Biegesensor-Anpassung: %1</translation>
    </message>
    <message>
        <source>Against the open design (θ_A0 %1 … %2 rad):</source>
        <translation>Gegenüber dem geöffneten Entwurf (θ_A0 %1 … %2 rad):</translation>
    </message>
    <message>
        <source>ID %1: start offset %2 rad, stroke shortfall %3 rad, over-flex used %4 rad</source>
        <translation>ID %1: Startversatz %2 rad, Hubfehlbetrag %3 rad, genutzte Überbeugung %4 rad</translation>
    </message>
    <message>
        <source>The open design has no feasible stroke to compare with.</source>
        <translation>Der geöffnete Entwurf hat keinen zulässigen Hub zum Vergleich.</translation>
    </message>
    <message>
        <source>%1: no servo has an intact sample (or it is not a log)</source>
        <translation>%1: kein Servo hat einen intakten Messwert (oder es ist kein Log)</translation>
    </message>
    <message>
        <source>%1 is drawn on the design</source>
        <translation>%1 ist im Entwurf eingezeichnet</translation>
    </message>
    <message>
        <source>Calibration that maps %1&apos;s measured extension onto the design&apos;s θ_A0 = %2 rad:</source>
        <translation>Kalibrierung, die die gemessene Streckung von %1 auf θ_A0 = %2 rad des Entwurfs abbildet:</translation>
    </message>
    <message>
        <source>ID %1: left as it is: %2</source>
        <translation>ID %1: bleibt unverändert: %2</translation>
    </message>
    <message>
        <source>ID %1: step_ref %2, θ_ref %3 rad, direction %4, soft limits %5…%6 (measured steps %7 … %8)</source>
        <translation>ID %1: step_ref %2, θ_ref %3 rad, Richtung %4, Software-Grenzen %5…%6 (gemessene Schritte %7 … %8)</translation>
    </message>
    <message>
        <source>Apply it to the design&apos;s motors (one step of Edit ▸ Undo)?</source>
        <translation>Auf die Motoren des Entwurfs anwenden (ein Schritt von Bearbeiten ▸ Rückgängig)?</translation>
    </message>
    <message>
        <source>Apply suggested calibration</source>
        <translation>Vorgeschlagene Kalibrierung anwenden</translation>
    </message>
</context>
<context>
    <name>dextra::ServoPanel</name>
    <message>
        <source>Torque</source>
        <translation>Drehmoment</translation>
    </message>
    <message>
        <source>Extension</source>
        <translation>Streckung</translation>
    </message>
    <message>
        <source>Flexion</source>
        <translation>Beugung</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Lever angle θ_A</source>
        <translation>Hebelwinkel θ_A</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Load</source>
        <translation>Last</translation>
    </message>
    <message>
        <source>Voltage</source>
        <translation>Spannung</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>Temperatur</translation>
    </message>
    <message>
        <source>Soft limits</source>
        <translation>Software-Grenzen</translation>
    </message>
    <message numerus="yes">
        <source>Jog by %n step(s)</source>
        <translation>
            <numerusform>Um %n Schritt verfahren</numerusform>
            <numerusform>Um %n Schritte verfahren</numerusform>
        </translation>
    </message>
    <message>
        <source>Drag to set the goal; released positions are sent</source>
        <translation>Ziehen, um das Ziel zu setzen; beim Loslassen wird die Position gesendet</translation>
    </message>
    <message>
        <source>Motor %1 (ID %2)</source>
        <translation>Motor %1 (ID %2)</translation>
    </message>
    <message>
        <source>%1 … %2 steps</source>
        <translation>%1 … %2 Schritte</translation>
    </message>
    <message>
        <source>Go to step %1</source>
        <translation>Auf Schrittposition %1 fahren</translation>
    </message>
    <message>
        <source>%1 steps</source>
        <translation>%1 Schritte</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 steps/s</source>
        <translation>%1 Schritte/s</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>%1 V</source>
        <translation>%1 V</translation>
    </message>
    <message>
        <source>%1 °C</source>
        <translation>%1 °C</translation>
    </message>
    <message>
        <source>Servo status</source>
        <translation>Servostatus</translation>
    </message>
    <message>
        <source>overload: at least %1 % for %2 s trips the protection</source>
        <translation>Überlast: mindestens %1 % für %2 s lösen den Schutz aus</translation>
    </message>
    <message>
        <source>outside %1…%2 V</source>
        <translation>außerhalb von %1…%2 V</translation>
    </message>
    <message>
        <source>over %1 °C: the servo switches its torque off</source>
        <translation>über %1 °C: der Servo schaltet sein Drehmoment ab</translation>
    </message>
    <message>
        <source>hot: the limit is %1 °C</source>
        <translation>heiß: die Grenze liegt bei %1 °C</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <source>Acknowledge</source>
        <translation>Quittieren</translation>
    </message>
    <message>
        <source>Acknowledge this servo&apos;s alarms (a protection that acted is re-armed)</source>
        <translation>Die Alarme dieses Servos quittieren (ein ausgelöster Schutz wird wieder scharf geschaltet)</translation>
    </message>
</context>
<context>
    <name>dextra::SpeedTestPanel</name>
    <message>
        <source>Run speed test</source>
        <translation>Geschwindigkeitstest starten</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>CSV exportieren…</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>PNG exportieren…</translation>
    </message>
    <message>
        <source>Motor 1 (ID 1)</source>
        <translation>Motor 1 (ID 1)</translation>
    </message>
    <message>
        <source>Motor 2 (ID 2)</source>
        <translation>Motor 2 (ID 2)</translation>
    </message>
    <message>
        <source> trials</source>
        <translation> Versuche</translation>
    </message>
    <message>
        <source>Flexion then extension, N times, between the motor&apos;s extension and flexion goals. Esc stops it.</source>
        <translation>Beugung, dann Streckung, N-mal, zwischen den Streck- und Beugezielen des Motors. Esc bricht ab.</translation>
    </message>
    <message>
        <source>Normalised flex signal, mean ± std over the trials (Fig. 9)</source>
        <translation>Normiertes Beugesignal, Mittelwert ± Standardabweichung über die Versuche (Abb. 9)</translation>
    </message>
    <message>
        <source>time since the command (ms)</source>
        <translation>Zeit seit dem Befehl (ms)</translation>
    </message>
    <message>
        <source>flexion (0–1)</source>
        <translation>Beugung (0–1)</translation>
    </message>
    <message>
        <source>Flexion</source>
        <translation>Beugung</translation>
    </message>
    <message>
        <source>Extension</source>
        <translation>Streckung</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Mean (ms)</source>
        <translation>Mittelwert (ms)</translation>
    </message>
    <message>
        <source>Std (ms)</source>
        <translation>Std.-Abw. (ms)</translation>
    </message>
    <message>
        <source>Thresholds: flexion from 5 % to 95 % of the flex signal, extension from 95 % to 5 %; latency from the encoder (√d extrapolation of the first motion).</source>
        <translation>Schwellen: Beugung von 5 % bis 95 % des Beugesignals, Streckung von 95 % bis 5 %; Latenz aus dem Encoder (√d-Extrapolation der ersten Bewegung).</translation>
    </message>
    <message>
        <source>Response latency</source>
        <translation>Ansprechlatenz</translation>
    </message>
    <message>
        <source>Extension latency</source>
        <translation>Strecklatenz</translation>
    </message>
    <message>
        <source>Flexion (limit to limit)</source>
        <translation>Beugung (Grenze zu Grenze)</translation>
    </message>
    <message>
        <source>Extension (limit to limit)</source>
        <translation>Streckung (Grenze zu Grenze)</translation>
    </message>
    <message>
        <source>Backlash latency</source>
        <translation>Spiel-Latenz</translation>
    </message>
    <message>
        <source>Motor travel, flexion</source>
        <translation>Motorweg, Beugung</translation>
    </message>
    <message>
        <source>Motor travel, extension</source>
        <translation>Motorweg, Streckung</translation>
    </message>
    <message>
        <source>Speed test done: latency %1 ms, flexion %2 ms, extension %3 ms.</source>
        <translation>Geschwindigkeitstest fertig: Latenz %1 ms, Beugung %2 ms, Streckung %3 ms.</translation>
    </message>
    <message>
        <source>Speed test done (no flex sensor): latency %1 ms.</source>
        <translation>Geschwindigkeitstest fertig (kein Beugesensor): Latenz %1 ms.</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <source>Export speed test</source>
        <translation>Geschwindigkeitstest exportieren</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 gespeichert.</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Export speed-test plot</source>
        <translation>Diagramm des Geschwindigkeitstests exportieren</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>Flexion ± std</source>
        <translation>Beugung ± Std.-Abw.</translation>
    </message>
    <message>
        <source>Extension ± std</source>
        <translation>Streckung ± Std.-Abw.</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Versuch</translation>
    </message>
    <message>
        <source>Latency (ms)</source>
        <translation>Latenz (ms)</translation>
    </message>
    <message>
        <source>Motor flexion (ms)</source>
        <translation>Motorbeugung (ms)</translation>
    </message>
    <message>
        <source>Flexion (ms)</source>
        <translation>Beugung (ms)</translation>
    </message>
    <message>
        <source>Outlier</source>
        <translation>Ausreißer</translation>
    </message>
    <message numerus="yes">
        <source>%1 of %n trial(s) excluded from the summary and the band as outliers (reason below).</source>
        <translation>
            <numerusform>%1 von %n Versuch als Ausreißer nicht in Zusammenfassung und Band (Grund unten).</numerusform>
            <numerusform>%1 von %n Versuchen als Ausreißer nicht in Zusammenfassung und Band (Grund unten).</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>All %n trial(s) in the summary: no outliers.</source>
        <translation>
            <numerusform>Der %n Versuch ist in der Zusammenfassung: keine Ausreißer.</numerusform>
            <numerusform>Alle %n Versuche in der Zusammenfassung: keine Ausreißer.</numerusform>
        </translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Excluded from the summary: %1</source>
        <translation>Nicht in der Zusammenfassung: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n outlier trial(s) excluded.</source>
        <translation>
            <numerusform>%n Ausreißer-Versuch ausgeschlossen.</numerusform>
            <numerusform>%n Ausreißer-Versuche ausgeschlossen.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>dextra::StrokePreview</name>
    <message>
        <source>Lever position along the stroke</source>
        <translation>Hebelstellung entlang des Hubs</translation>
    </message>
    <message>
        <source>Play the stroke at the servo&apos;s predicted speed (slowed down)</source>
        <translation>Den Hub mit der vorhergesagten Geschwindigkeit des Servos abspielen (verlangsamt)</translation>
    </message>
    <message>
        <source>×</source>
        <translation>×</translation>
    </message>
    <message>
        <source> slower</source>
        <translation> langsamer</translation>
    </message>
    <message>
        <source>No stroke to preview: %1</source>
        <translation>Kein Hub für die Vorschau: %1</translation>
    </message>
    <message>
        <source>θ_A %1 (+%2) · pulled %3 of %4 · cos φ %5
Predicted stroke time %6 (flexion %7, force margin %8, %9 at %10 V)</source>
        <translation>θ_A %1 (+%2) · gezogen %3 von %4 · cos φ %5
Vorhergesagte Hubzeit %6 (Beugung %7, Kraftreserve %8, %9 bei %10 V)</translation>
    </message>
</context>
<context>
    <name>dextra::SymbolDisplay</name>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>Rock</source>
        <translation>Stein</translation>
    </message>
    <message>
        <source>Paper</source>
        <translation>Papier</translation>
    </message>
    <message>
        <source>Scissors</source>
        <translation>Schere</translation>
    </message>
</context>
<context>
    <name>dextra::TensionPlot</name>
    <message>
        <source>Tendon tension along the stroke: required vs available</source>
        <translation>Sehnenzugkraft entlang des Hubs: benötigt und verfügbar</translation>
    </message>
    <message>
        <source>required (fingers, capstan)</source>
        <translation>benötigt (Finger, Seilreibung)</translation>
    </message>
    <message>
        <source>available (servo at stall)</source>
        <translation>verfügbar (Servo im Stillstand)</translation>
    </message>
    <message>
        <source>Δθ_A from the start (%1)</source>
        <translation>Δθ_A ab dem Start (%1)</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>rad</source>
        <translation>rad</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Nothing to plot. %1</source>
        <translation>Nichts darzustellen. %1</translation>
    </message>
</context>
<context>
    <name>dextra::TolerancePanel</name>
    <message>
        <source>Run</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>± band of every printed dimension: R_A, R_B, H, L and the lever&apos;s anchor hole</source>
        <translation>± Band jedes gedruckten Maßes: R_A, R_B, H, L und das Ankerloch des Hebels</translation>
    </message>
    <message>
        <source>The same seed gives the same band</source>
        <translation>Derselbe Startwert ergibt dasselbe Band</translation>
    </message>
    <message>
        <source>uniform</source>
        <translation>gleichverteilt</translation>
    </message>
    <message>
        <source>normal (σ = tolerance/3)</source>
        <translation>normal (σ = Toleranz/3)</translation>
    </message>
    <message>
        <source>Printing tolerance</source>
        <translation>Drucktoleranz</translation>
    </message>
    <message>
        <source>Distribution</source>
        <translation>Verteilung</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Stichproben</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>The design changed: Run again for its band.</source>
        <translation>Der Entwurf hat sich geändert: für sein Band erneut starten.</translation>
    </message>
    <message>
        <source>Run draws the printed hands and shows how much their strokes spread.</source>
        <translation>Starten zieht gedruckte Hände und zeigt, wie stark ihre Hübe streuen.</translation>
    </message>
    <message>
        <source>Cancelled after %1 of %2 samples.</source>
        <translation>Abgebrochen nach %1 von %2 Stichproben.</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <source>std</source>
        <translation>Std.-Abw.</translation>
    </message>
    <message>
        <source>5–95 %</source>
        <translation>5–95 %</translation>
    </message>
    <message>
        <source>min – max</source>
        <translation>Min – Max</translation>
    </message>
    <message>
        <source>Δθ_A (°)</source>
        <translation>Δθ_A (°)</translation>
    </message>
    <message>
        <source>cos φ0</source>
        <translation>cos φ0</translation>
    </message>
    <message>
        <source>stroke time (ms)</source>
        <translation>Hubzeit (ms)</translation>
    </message>
    <message>
        <source>force margin (×)</source>
        <translation>Kraftreserve (×)</translation>
    </message>
    <message>
        <source>Still feasible: &lt;b&gt;%1 %&lt;/b&gt; of %2 prints; the finger closes in &lt;b&gt;%3 %&lt;/b&gt;.</source>
        <translation>Noch machbar: &lt;b&gt;%1 %&lt;/b&gt; von %2 Drucken; der Finger schließt in &lt;b&gt;%3 %&lt;/b&gt;.</translation>
    </message>
</context>
<context>
    <name>dextra::play</name>
    <message>
        <source>window: must be in [%1, %2], got %3</source>
        <translation>Abstimmungsfenster: muss in [%1, %2] liegen, ist aber %3</translation>
    </message>
    <message>
        <source>beat probability: must be in [0, 1], got %1</source>
        <translation>Gewinnwahrscheinlichkeit: muss in [0, 1] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>hold-off: must be in [0, 10] s, got %1</source>
        <translation>Sperrzeit: muss in [0, 10] s liegen, ist aber %1</translation>
    </message>
    <message>
        <source>minimum confidence: must be in [0, 1], got %1</source>
        <translation>Mindestkonfidenz: muss in [0, 1] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>idle reset: must be in [0, 3600] s, got %1</source>
        <translation>Leerlauf-Rücksetzung: muss in [0, 3600] s liegen, ist aber %1</translation>
    </message>
    <message>
        <source>no hand (&quot;%1&quot;)</source>
        <translation>keine Hand („%1“)</translation>
    </message>
    <message>
        <source>symbol: unknown &quot;%1&quot; (expected rock, paper or scissors)</source>
        <translation>symbol: unbekannt „%1“ (erwartet: rock, paper oder scissors)</translation>
    </message>
    <message>
        <source>confidence: must be in [0, 1], got %1</source>
        <translation>confidence: muss in [0, 1] liegen, ist aber %1</translation>
    </message>
    <message>
        <source>t: must be a finite number ≥ 0 (ms), got %1</source>
        <translation>t: muss eine endliche Zahl ≥ 0 sein (ms), ist aber %1</translation>
    </message>
    <message>
        <source>not a JSON object (%1)</source>
        <translation>kein JSON-Objekt (%1)</translation>
    </message>
    <message>
        <source>symbol: a string is required</source>
        <translation>symbol: eine Zeichenkette ist erforderlich</translation>
    </message>
    <message>
        <source>confidence: must be a number</source>
        <translation>confidence: muss eine Zahl sein</translation>
    </message>
    <message>
        <source>t: must be a number (ms)</source>
        <translation>t: muss eine Zahl sein (ms)</translation>
    </message>
    <message>
        <source>empty message</source>
        <translation>leere Nachricht</translation>
    </message>
    <message>
        <source>text form: expected &quot;symbol [confidence [t]]&quot;, got %1 fields</source>
        <translation>Textform: „symbol [confidence [t]]“ erwartet, aber %1 Felder erhalten</translation>
    </message>
    <message>
        <source>symbol: &quot;%1&quot; is not a word</source>
        <translation>symbol: „%1“ ist kein Wort</translation>
    </message>
    <message>
        <source>confidence: &quot;%1&quot; is not a number</source>
        <translation>confidence: „%1“ ist keine Zahl</translation>
    </message>
    <message>
        <source>t: &quot;%1&quot; is not a number</source>
        <translation>t: „%1“ ist keine Zahl</translation>
    </message>
    <message>
        <source>message: %1 bytes, the limit is %2</source>
        <translation>Nachricht: %1 Bytes, die Grenze ist %2</translation>
    </message>
    <message>
        <source>message contains a NUL byte</source>
        <translation>Nachricht enthält ein NUL-Byte</translation>
    </message>
    <message>
        <source>line %1: %2</source>
        <translation>Zeile %1: %2</translation>
    </message>
    <message>
        <source>time: expected milliseconds ≥ 0, got &quot;%1&quot;</source>
        <translation>Zeit: Millisekunden ≥ 0 erwartet, aber „%1“ erhalten</translation>
    </message>
    <message>
        <source>time: %1 ms is before the previous line&apos;s %2 ms</source>
        <translation>Zeit: %1 ms liegt vor den %2 ms der vorherigen Zeile</translation>
    </message>
    <message>
        <source>%1: cannot open the prediction log (%2)</source>
        <translation>%1: Vorhersageprotokoll kann nicht geöffnet werden (%2)</translation>
    </message>
    <message>
        <source>%1: %2 bytes, the limit for a prediction log is %3</source>
        <translation>%1: %2 Bytes, die Grenze für ein Vorhersageprotokoll ist %3</translation>
    </message>
</context>
<context>
    <name>dextra::play::PlaySession</name>
    <message>
        <source>no output</source>
        <translation>keine Ausgabe</translation>
    </message>
    <message>
        <source>stopped before arrival</source>
        <translation>vor dem Erreichen des Ziels angehalten</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Design and control the Dextra hand</source>
        <translation>Die Dextra-Hand entwerfen und steuern</translation>
    </message>
    <message>
        <source>Connect the Control workspace to this serial port at start (&quot;sim&quot;: the simulated hand).</source>
        <translation>Den Arbeitsbereich Steuerung beim Start mit diesem seriellen Port verbinden („sim“: die simulierte Hand).</translation>
    </message>
    <message>
        <source>Start the Play workspace in exhibition mode (a kiosk).</source>
        <translation>Den Arbeitsbereich Spiel im Ausstellungsmodus starten (ein Kiosk).</translation>
    </message>
    <message>
        <source>Design file (.json) or recording (.csv) to open</source>
        <translation>Zu öffnende Design-Datei (.json) oder Aufzeichnung (.csv)</translation>
    </message>
    <message>
        <source>Start on this workspace: design, control, play or recordings.</source>
        <translation>Mit diesem Arbeitsbereich starten: design, control, play oder recordings.</translation>
    </message>
    <message>
        <source>With a recording: draw its measured lever range on the Design workspace, as the Recordings workspace&apos;s &quot;Show on design&quot; does, and start there.</source>
        <translation>Mit einer Aufzeichnung: ihren gemessenen Hebelbereich im Arbeitsbereich Entwurf einzeichnen, wie es „Im Entwurf zeigen“ im Arbeitsbereich Aufzeichnungen tut, und dort beginnen.</translation>
    </message>
    <message>
        <source>Quit as soon as the window has painted its first frame (a start-up check).</source>
        <translation>Beenden, sobald das Fenster sein erstes Bild gezeichnet hat (eine Startprüfung).</translation>
    </message>
</context>
<context>
    <name>units</name>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 rad</source>
        <translation>%1 rad</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 ms</translation>
    </message>
</context>
</TS>
