<?xml version="1.0"?>
<!--
  The phasebal wire protocol: every message that crosses the air between the
  ground station and a Crazyflie (app channel, CRTP port 13 ch 2, <= 30 bytes)
  and between Crazyflies (P2P broadcast, <= 57 bytes). MAVLink v1 framing
  (8 bytes overhead), so an app-channel message carries at most 22 payload
  bytes. Regenerate with: python protocol/generate.py
  Bump PB_PROTOCOL_VERSION on every change to this file that changes a
  message or an enum value. PB_HELLO (id 0) is frozen: never change it.
-->
<mavlink>
  <version>1</version>
  <dialect>0</dialect>
  <enums>
    <enum name="PB_PROTOCOL">
      <description>Protocol version carried by PB_HELLO and PB_COMMAND.</description>
      <entry value="4" name="PB_PROTOCOL_VERSION">
        <description>Version of this definition; drone and ground must agree. v2 added PB_CFG_TIMING; v3 the run limit, the beacon's sender rule, the app's error codes and the app's state names; v4 the positioning part (Lighthouse, Loco) and the ground-link policy, the position byte of PB_STATUS.</description>
      </entry>
    </enum>
    <enum name="PB_ROLE">
      <description>Who sent a PB_HELLO.</description>
      <entry value="1" name="PB_ROLE_GROUND"><description>Ground station.</description></entry>
      <entry value="2" name="PB_ROLE_DRONE"><description>Crazyflie running app_phasebal.</description></entry>
    </enum>
    <enum name="PB_STATE">
      <description>Mission state of one drone (the app's state machine, mission_fsm.h; one name everywhere: wire, telemetry, docs).</description>
      <entry value="0" name="PB_STATE_IDLE"><description>On the ground, no accepted mission (also after every landing).</description></entry>
      <entry value="1" name="PB_STATE_CONFIGURED"><description>On the ground, mission accepted.</description></entry>
      <entry value="2" name="PB_STATE_TAKEOFF"><description>High-level take-off to the mission height.</description></entry>
      <entry value="3" name="PB_STATE_HOVER"><description>Holding position at height after the take-off.</description></entry>
      <entry value="4" name="PB_STATE_GOTO_START"><description>High-level go-to the start pose.</description></entry>
      <entry value="5" name="PB_STATE_HOLD"><description>Holding the start pose, ready to start.</description></entry>
      <entry value="6" name="PB_STATE_RUN"><description>Phase law running.</description></entry>
      <entry value="7" name="PB_STATE_LANDING"><description>High-level landing on command.</description></entry>
      <entry value="9" name="PB_STATE_ABORT"><description>Failsafe landing, or motors stopped by the supervisor; see last_error.</description></entry>
    </enum>
    <enum name="PB_AGENT_FLAG" bitmask="true">
      <description>Condition bits in PB_BEACON and PB_STATUS.</description>
      <entry value="1" name="PB_AGENT_FLAG_IN_TUBE"><description>|e| below delta.</description></entry>
      <entry value="2" name="PB_AGENT_FLAG_SATURATED"><description>Turn rate limited at u_max.</description></entry>
      <entry value="4" name="PB_AGENT_FLAG_MOCAP_FRESH"><description>Last MoCap pose younger than the MoCap timeout.</description></entry>
      <entry value="8" name="PB_AGENT_FLAG_BATTERY_LOW"><description>Battery below the mission threshold.</description></entry>
      <entry value="16" name="PB_AGENT_FLAG_POSITION_OK"><description>The position source's verdict is OK (any positioning system; since v4).</description></entry>
    </enum>
    <enum name="PB_CMD">
      <description>Commands of PB_COMMAND; each is answered by PB_COMMAND_ACK.</description>
      <entry value="1" name="PB_CMD_TAKEOFF"><description>Take off to the mission height.</description></entry>
      <entry value="2" name="PB_CMD_GO_TO_START"><description>Fly to this agent's start pose.</description></entry>
      <entry value="3" name="PB_CMD_START"><description>Start the phase law.</description></entry>
      <entry value="4" name="PB_CMD_LAND"><description>Land (stop streaming, HL land, relax priority).</description></entry>
      <entry value="5" name="PB_CMD_ABORT"><description>Abort: failsafe landing now, from any state.</description></entry>
      <entry value="6" name="PB_CMD_HEARTBEAT"><description>Ground link alive; resets the heartbeat timeout.</description></entry>
    </enum>
    <enum name="PB_RESULT">
      <description>Result codes of PB_COMMAND_ACK, PB_CONFIG_ACK and PB_HELLO.</description>
      <entry value="0" name="PB_RESULT_OK"><description>Accepted.</description></entry>
      <entry value="1" name="PB_RESULT_VERSION_MISMATCH"><description>Protocol versions differ (both are in PB_HELLO).</description></entry>
      <entry value="2" name="PB_RESULT_WRONG_MISSION"><description>mission_id is not the accepted mission.</description></entry>
      <entry value="3" name="PB_RESULT_CONFIG_INCOMPLETE"><description>Commit before every configuration part arrived.</description></entry>
      <entry value="4" name="PB_RESULT_CONFIG_CHECKSUM"><description>Configuration CRC-32 differs from the commit's.</description></entry>
      <entry value="5" name="PB_RESULT_CONFIG_INVALID"><description>The drone refused the configuration; detail is the PB_LAW_STATUS or PB_APP_CHECK code.</description></entry>
      <entry value="6" name="PB_RESULT_NOT_CONFIGURED"><description>Command needs an accepted mission.</description></entry>
      <entry value="7" name="PB_RESULT_WRONG_STATE"><description>Command not allowed in the current state.</description></entry>
      <entry value="8" name="PB_RESULT_UNSAFE"><description>A safety check refused it (battery, MoCap, arena, supervisor); detail is the PB_FAILSAFE code.</description></entry>
    </enum>
    <enum name="PB_LAW_STATUS">
      <description>Status codes of the control core (pbStatus_t, pb_status.h): a refused configuration's detail, or the last error. Each names a mission key or a step input.</description>
      <entry value="0" name="PB_LAW_STATUS_OK"><description>No error.</description></entry>
      <entry value="1" name="PB_LAW_STATUS_CURVE_KIND"><description>curve.kind: unknown curve kind.</description></entry>
      <entry value="2" name="PB_LAW_STATUS_CURVE_DIRECTION"><description>curve.direction: unknown direction.</description></entry>
      <entry value="3" name="PB_LAW_STATUS_CURVE_A"><description>curve.a: semi-axis a not finite, not positive, or b/a outside 0.1..10.</description></entry>
      <entry value="4" name="PB_LAW_STATUS_CURVE_B"><description>curve.b: semi-axis b not finite, not positive, b/a outside 0.1..10, or not a for a circle.</description></entry>
      <entry value="5" name="PB_LAW_STATUS_CURVE_CENTER"><description>curve.center: not finite or more than 1000 m from the origin.</description></entry>
      <entry value="6" name="PB_LAW_STATUS_CURVE_ROTATION"><description>curve.rotation_deg: not finite or above 1000 rad in magnitude.</description></entry>
      <entry value="7" name="PB_LAW_STATUS_KC"><description>law.Kc: barrier gain not finite or not positive.</description></entry>
      <entry value="8" name="PB_LAW_STATUS_K"><description>law.K: coupling gain not finite.</description></entry>
      <entry value="9" name="PB_LAW_STATUS_DELTA"><description>law.delta: tube half-width not finite or not positive.</description></entry>
      <entry value="10" name="PB_LAW_STATUS_SPEED"><description>law.speed: not finite or not positive.</description></entry>
      <entry value="11" name="PB_LAW_STATUS_U_MAX"><description>law.u_max: not finite or below speed times the largest curvature.</description></entry>
      <entry value="12" name="PB_LAW_STATUS_RATE"><description>law.rate_hz: not finite, not positive or above 1000 Hz.</description></entry>
      <entry value="13" name="PB_LAW_STATUS_N_AGENTS"><description>agents: swarm size outside 1..64.</description></entry>
      <entry value="14" name="PB_LAW_STATUS_HARMONICS"><description>law.harmonics: neither splay nor 0..32.</description></entry>
      <entry value="15" name="PB_LAW_STATUS_PEER_TIMEOUT"><description>law.peer_timeout_s: not finite or not positive.</description></entry>
      <entry value="16" name="PB_LAW_STATUS_SAMPLED_CORRECTION"><description>law.sampled_correction: neither 0 nor 1.</description></entry>
      <entry value="17" name="PB_LAW_STATUS_RATE_LOW"><description>law.rate_hz: too low for this ellipse, speed and delta (the sampling residual would exceed 0.1 % of delta).</description></entry>
      <entry value="18" name="PB_LAW_STATUS_SPEED_LATENCY"><description>law.speed: too fast for this ellipse and delta (25 ms of measurement latency would move e by more than 10 % of delta).</description></entry>
      <entry value="32" name="PB_LAW_STATUS_NULL"><description>A required pointer argument was NULL.</description></entry>
      <entry value="33" name="PB_LAW_STATUS_POSE"><description>Step input: pose not finite or beyond 10000.</description></entry>
      <entry value="34" name="PB_LAW_STATUS_MEMORY"><description>Step input: the law's memory of commanded turn rates is not 0..32 finite entries.</description></entry>
      <entry value="35" name="PB_LAW_STATUS_PEER_COUNT"><description>Step input: peer count outside 0..64.</description></entry>
      <entry value="36" name="PB_LAW_STATUS_NOT_CONFIGURED"><description>The law has no valid configuration yet.</description></entry>
      <entry value="37" name="PB_LAW_STATUS_NON_FINITE"><description>The step computed a non-finite or out-of-range turn rate, phase or zeta; nothing was applied.</description></entry>
    </enum>
    <enum name="PB_APP_CHECK">
      <description>The app's own configuration checks (last_error, and detail of CONFIG_INVALID): the mission was refused on the ground, nothing flew.</description>
      <entry value="64" name="PB_APP_CHECK_RATE"><description>law.rate_hz not one the app runs: 1000/k Hz for a whole k of 2..20 (the app steps on whole 1 ms ticks, at most 20 ms apart).</description></entry>
      <entry value="65" name="PB_APP_CHECK_AGENT_INDEX"><description>Agent index not below the swarm size.</description></entry>
      <entry value="66" name="PB_APP_CHECK_HEIGHT"><description>flight.height_m outside the arena box or below 0.2 m.</description></entry>
      <entry value="67" name="PB_APP_CHECK_HEADING_MODE"><description>law.heading_mode neither yaw nor virtual.</description></entry>
      <entry value="68" name="PB_APP_CHECK_ARENA"><description>safety.arena_min/arena_max: box empty or not finite.</description></entry>
      <entry value="69" name="PB_APP_CHECK_START_ARENA"><description>Start position outside the arena box.</description></entry>
      <entry value="70" name="PB_APP_CHECK_START_TUBE"><description>Start pose not inside the tube (|e| &lt; delta).</description></entry>
      <entry value="71" name="PB_APP_CHECK_LIMITS"><description>A timeout, margin, battery or time limit not finite or not positive.</description></entry>
      <entry value="72" name="PB_APP_CHECK_LAG"><description>phasebal.velLag or phasebal.yawLag outside [0, 1] s (a stored value from before the check): write a valid value.</description></entry>
      <entry value="73" name="PB_APP_CHECK_POSITIONING"><description>positioning.*: system or ground link unknown, std_max_m not in (0, 10] m, health_timeout_s not in (0, 60] s, or min_base_stations not 1..16 (Lighthouse).</description></entry>
    </enum>
    <enum name="PB_FAILSAFE">
      <description>Failsafes: the drone leaves the mission by itself and lands (state ABORT), with this code as last_error. A drone whose supervisor stopped the motors (tumbled, locked) is not asked to land.</description>
      <entry value="80" name="PB_FAILSAFE_MOCAP"><description>MoCap pose older than safety.mocap_timeout_s (in RUN: first a hover hold) and then older than twice that: lands.</description></entry>
      <entry value="81" name="PB_FAILSAFE_HEARTBEAT"><description>Ground heartbeat older than safety.heartbeat_timeout_s: lands.</description></entry>
      <entry value="82" name="PB_FAILSAFE_TUBE"><description>In RUN, |e| of the current step at or beyond delta + safety.tube_margin_m: lands.</description></entry>
      <entry value="83" name="PB_FAILSAFE_ARENA_EXIT"><description>Estimate outside the arena box: lands.</description></entry>
      <entry value="84" name="PB_FAILSAFE_BATTERY"><description>Battery: filtered voltage below safety.battery_min_v for 2 s, or the firmware's low-battery state: lands (and refuses take-off).</description></entry>
      <entry value="85" name="PB_FAILSAFE_ABORT"><description>Abort command (PB_CMD_ABORT or the param phasebal.abort): lands from any state.</description></entry>
      <entry value="87" name="PB_FAILSAFE_TUMBLED"><description>The supervisor reports the drone tumbled: motors stopped by the firmware.</description></entry>
      <entry value="89" name="PB_FAILSAFE_LAW_STEP"><description>The law refused a step input (the console names it): lands.</description></entry>
      <entry value="90" name="PB_FAILSAFE_HL"><description>The high-level commander refused a call: a refused take-off stays on the ground, a refused go-to lands.</description></entry>
      <entry value="91" name="PB_FAILSAFE_RUN_TIME"><description>Longer in RUN than the mission's run limit (flight.maneuver_s plus a margin), as when the ground died with heartbeats off: lands.</description></entry>
      <entry value="92" name="PB_FAILSAFE_SETPOINT"><description>A setpoint was not finite or out of range: it is not sent; lands from the last good one.</description></entry>
      <entry value="93" name="PB_FAILSAFE_CANNOT_FLY"><description>The supervisor does not let the drone fly (locked, crashed, not armed): motors stopped by the firmware; refuses take-off.</description></entry>
      <entry value="94" name="PB_FAILSAFE_POSITION"><description>Lighthouse or Loco position lost: the estimator's position std. dev. above twice positioning.std_max_m, or the system's health bad for twice positioning.health_timeout_s (in RUN first a hover hold): lands. Also refuses take-off while the position is not ready.</description></entry>
      <entry value="95" name="PB_FAILSAFE_ALONE"><description>With safety.ground_link = optional, in RUN without the ground and a peer silent: nobody watches and the swarm is no longer whole: lands.</description></entry>
    </enum>
    <enum name="PB_APP_NOTE">
      <description>Notes in last_error that do not land the drone.</description>
      <entry value="86" name="PB_APP_NOTE_PEER_SILENT"><description>A peer fell silent: it leaves the coupling sum after law.peer_timeout_s; the drone keeps flying its curve.</description></entry>
      <entry value="88" name="PB_APP_NOTE_VERSION"><description>A message of another protocol version was refused.</description></entry>
      <entry value="96" name="PB_APP_NOTE_GROUND_LOST"><description>With safety.ground_link = optional, the ground heartbeat was lost in RUN: the drone flies on while its position, its peers and its run limit allow.</description></entry>
    </enum>
    <enum name="PB_WIRE_REASON">
      <description>Why a decoder rejected a packet (C pbWireDecode and Python decode alike).</description>
      <entry value="0" name="PB_WIRE_REASON_OK"><description>Valid packet.</description></entry>
      <entry value="1" name="PB_WIRE_REASON_LENGTH"><description>Packet length differs from the message's fixed length.</description></entry>
      <entry value="2" name="PB_WIRE_REASON_FRAMING"><description>Start byte is not MAVLink v1 (0xFE).</description></entry>
      <entry value="3" name="PB_WIRE_REASON_CRC"><description>CRC-16/MCRF4XX with CRC_EXTRA mismatch.</description></entry>
      <entry value="4" name="PB_WIRE_REASON_UNKNOWN_MESSAGE"><description>Message id not in this protocol.</description></entry>
      <entry value="5" name="PB_WIRE_REASON_VERSION"><description>protocol_version differs from ours.</description></entry>
      <entry value="6" name="PB_WIRE_REASON_RANGE"><description>A field is outside its range or enum.</description></entry>
      <entry value="7" name="PB_WIRE_REASON_NOT_FINITE"><description>A float field is NaN or infinite.</description></entry>
      <entry value="8" name="PB_WIRE_REASON_BUFFER"><description>Output buffer too small (encoders).</description></entry>
      <entry value="9" name="PB_WIRE_REASON_NULL"><description>Null pointer argument (C only).</description></entry>
    </enum>
    <enum name="PB_CURVE_KIND">
      <description>Curve kinds (pbCurveKind_t).</description>
      <entry value="0" name="PB_CURVE_KIND_CIRCLE"><description>Circle of radius a (b = a).</description></entry>
      <entry value="1" name="PB_CURVE_KIND_ELLIPSE"><description>Ellipse with semi-axes a, b.</description></entry>
    </enum>
    <enum name="PB_POSITIONING">
      <description>How the drone knows its position (positioning.system; since v4).</description>
      <entry value="0" name="PB_POSITIONING_MOCAP"><description>External poses from motion capture, streamed by the ground.</description></entry>
      <entry value="1" name="PB_POSITIONING_LIGHTHOUSE"><description>Lighthouse deck and base stations: estimated onboard.</description></entry>
      <entry value="2" name="PB_POSITIONING_LOCO"><description>Loco deck and UWB anchors: estimated onboard.</description></entry>
    </enum>
    <enum name="PB_GROUND_LINK">
      <description>What losing the ground heartbeat means (safety.ground_link; since v4).</description>
      <entry value="0" name="PB_GROUND_LINK_REQUIRED"><description>Land (PB_FAILSAFE_HEARTBEAT).</description></entry>
      <entry value="1" name="PB_GROUND_LINK_OPTIONAL"><description>In RUN fly on while position, peers and run limit allow; elsewhere land.</description></entry>
    </enum>
    <enum name="PB_HEADING_MODE">
      <description>How the drone realises the unicycle heading.</description>
      <entry value="0" name="PB_HEADING_MODE_YAW"><description>Body-frame velocity plus yaw rate (PID controller).</description></entry>
      <entry value="1" name="PB_HEADING_MODE_VIRTUAL"><description>Virtual heading integrated onboard, world-frame velocity.</description></entry>
    </enum>
    <enum name="PB_CFG_RANGE">
      <description>The ranges a configuration is checked against, in whole units (ms, mm/s, s): the one definition that pb_wire.h, the Python codec and the mission loader take theirs from.</description>
      <entry value="500" name="PB_CFG_RANGE_HL_DURATION_MIN_MS"><description>PB_CFG_TIMING takeoff_s and land_s: shortest high-level take-off or landing, in ms.</description></entry>
      <entry value="10000" name="PB_CFG_RANGE_HL_DURATION_MAX_MS"><description>PB_CFG_TIMING takeoff_s and land_s: longest high-level take-off or landing, in ms.</description></entry>
      <entry value="100" name="PB_CFG_RANGE_GOTO_SPEED_MIN_MM_S"><description>PB_CFG_TIMING goto_speed: slowest go-to-start, in mm/s.</description></entry>
      <entry value="2000" name="PB_CFG_RANGE_GOTO_SPEED_MAX_MM_S"><description>PB_CFG_TIMING goto_speed: fastest go-to-start, in mm/s.</description></entry>
      <entry value="1" name="PB_CFG_RANGE_RUN_LIMIT_MIN_S"><description>PB_CFG_TIMING run_limit_s: shortest limit on the time in RUN, in s.</description></entry>
      <entry value="3600" name="PB_CFG_RANGE_RUN_LIMIT_MAX_S"><description>PB_CFG_TIMING run_limit_s: longest limit on the time in RUN, in s.</description></entry>
    </enum>
    <enum name="PB_CFG_POSITIONING_RANGE">
      <description>PB_CFG_POSITIONING's upper bounds (whole mm, ms, base stations), the one definition pb_wire.h, the Python codec and the mission loader take theirs from (a separate enum: MAVLink enum values are unique).</description>
      <entry value="10000" name="PB_CFG_POSITIONING_RANGE_STD_MAX_MM"><description>std_max_mm: largest estimator std. dev. bound, in mm.</description></entry>
      <entry value="60000" name="PB_CFG_POSITIONING_RANGE_HEALTH_TIMEOUT_MAX_MS"><description>health_timeout_ms: longest positioning-health timeout, in ms.</description></entry>
      <entry value="16" name="PB_CFG_POSITIONING_RANGE_BASE_STATIONS_MAX"><description>min_base_stations: most Lighthouse base stations a mission may require (the deck's 16 channels).</description></entry>
    </enum>
  </enums>
  <messages>
    <message id="0" name="PB_HELLO">
      <description>FROZEN. Version handshake, either direction. The ground sends role GROUND, peer_version 0; the drone answers with its own version, the ground's in peer_version and result OK or VERSION_MISMATCH.</description>
      <field type="uint8_t" name="protocol_version">Sender's PB_PROTOCOL_VERSION.</field>
      <field type="uint8_t" name="peer_version">Version last heard from the other side, 0 if none.</field>
      <field type="uint8_t" name="role" enum="PB_ROLE">Sender's role.</field>
      <field type="uint8_t" name="result" enum="PB_RESULT">OK or VERSION_MISMATCH (drone's answer); OK from the ground.</field>
    </message>
    <message id="1" name="PB_BEACON">
      <description>Phase beacon, P2P broadcast by every flying drone at 20 Hz or more in its slot. The MAVLink sequence number counts beacons (beacon loss). Since v3 the header's system id must be sender + 1 (RANGE on sender otherwise): a beacon whose index does not match its sender is refused.</description>
      <field type="float" name="curve_phase" units="rad">Sender's curve phase at its measured pose, [0, 2 pi].</field>
      <field type="uint16_t" name="mission_id">Mission the sender flies; beacons of other missions are ignored.</field>
      <field type="uint8_t" name="sender">Sender's agent index, 0..N-1; equals the header's system id - 1.</field>
      <field type="uint8_t" name="state" enum="PB_STATE">Sender's mission state.</field>
      <field type="uint8_t" name="flags" enum="PB_AGENT_FLAG" display="bitmask">Sender's condition bits.</field>
    </message>
    <message id="2" name="PB_COMMAND">
      <description>Ground to drone command; answered by PB_COMMAND_ACK.</description>
      <field type="uint16_t" name="mission_id">Mission the command is for.</field>
      <field type="uint8_t" name="command" enum="PB_CMD">What to do.</field>
      <field type="uint8_t" name="protocol_version">Ground's PB_PROTOCOL_VERSION.</field>
    </message>
    <message id="3" name="PB_COMMAND_ACK">
      <description>Drone to ground answer to one PB_COMMAND.</description>
      <field type="uint16_t" name="mission_id">Drone's accepted mission (0 if none).</field>
      <field type="uint8_t" name="command" enum="PB_CMD">Command being answered.</field>
      <field type="uint8_t" name="result" enum="PB_RESULT">Outcome.</field>
      <field type="uint8_t" name="detail">Result detail (PB_LAW_STATUS or PB_APP_CHECK for CONFIG_INVALID, PB_FAILSAFE reason for UNSAFE), 0 otherwise.</field>
      <field type="uint8_t" name="state" enum="PB_STATE">Drone state after the command.</field>
      <field type="uint8_t" name="command_seq">MAVLink sequence number of the command packet answered.</field>
    </message>
    <message id="4" name="PB_STATUS">
      <description>Drone to ground telemetry, a few Hz.</description>
      <field type="float" name="curve_phase" units="rad">Own curve phase, [0, 2 pi].</field>
      <field type="float" name="u" units="rad/s">Turn rate being applied, + = CCW.</field>
      <field type="float" name="e_norm" units="m">|e|, distance from the contact point.</field>
      <field type="uint16_t" name="mission_id">Accepted mission (0 if none).</field>
      <field type="uint16_t" name="battery_mv" units="mV">Battery voltage.</field>
      <field type="uint8_t" name="state" enum="PB_STATE">Mission state.</field>
      <field type="uint8_t" name="fresh_peers">Peers younger than the peer timeout, 0..N.</field>
      <field type="uint8_t" name="beacon_loss" units="%">Beacons lost over the last second, 0..100.</field>
      <field type="uint8_t" name="last_error">Last error code: PB_LAW_STATUS, PB_APP_CHECK, PB_FAILSAFE or PB_APP_NOTE; 0 if none.</field>
      <field type="uint8_t" name="flags" enum="PB_AGENT_FLAG" display="bitmask">Condition bits.</field>
      <field type="uint8_t" name="position">Position source (since v4): bits 0-1 the verdict (0 OK, 1 HOLD, 2 LOST), bits 2-7 why it is not OK (position_source.h PB_POS_WHY_* shifted left by 2).</field>
    </message>
    <message id="10" name="PB_CFG_CURVE">
      <description>Mission configuration part 1/7: curve geometry.</description>
      <field type="float" name="a" units="m">Semi-axis along the curve's x axis (circle: radius).</field>
      <field type="float" name="b" units="m">Semi-axis along the curve's y axis (circle: = a).</field>
      <field type="float" name="center_x" units="m">Curve centre, world frame.</field>
      <field type="float" name="center_y" units="m">Curve centre, world frame.</field>
      <field type="float" name="rotation" units="rad">Curve x axis from the world x axis.</field>
      <field type="uint16_t" name="mission_id">Mission this part belongs to (nonzero).</field>
    </message>
    <message id="11" name="PB_CFG_LAW">
      <description>Mission configuration part 2/7: law gains.</description>
      <field type="float" name="kc" units="m">Barrier gain Kc.</field>
      <field type="float" name="k">Phase coupling gain K (&gt; 0 balances, &lt; 0 synchronises).</field>
      <field type="float" name="delta" units="m">Tube half-width.</field>
      <field type="float" name="speed" units="m/s">Forward speed v.</field>
      <field type="float" name="u_max" units="rad/s">Turn-rate limit (ground fills the default 1.5 v kappa_max).</field>
      <field type="uint16_t" name="mission_id">Mission this part belongs to (nonzero).</field>
    </message>
    <message id="12" name="PB_CFG_FLIGHT">
      <description>Mission configuration part 3/7: rates, swarm and modes.</description>
      <field type="float" name="height" units="m">Flight height.</field>
      <field type="float" name="rate_hz" units="Hz">Control rate.</field>
      <field type="float" name="peer_timeout_s" units="s">Peers older than this leave the coupling sum.</field>
      <field type="uint16_t" name="mission_id">Mission this part belongs to (nonzero).</field>
      <field type="uint8_t" name="curve_kind" enum="PB_CURVE_KIND">Curve kind.</field>
      <field type="int8_t" name="direction">Travel direction (pbDirection_t): +1 CCW, -1 CW.</field>
      <field type="uint8_t" name="n_agents">Swarm size N, 1..64.</field>
      <field type="uint8_t" name="agent_index">This drone's index, 0..N-1.</field>
      <field type="int8_t" name="harmonics">Coupling harmonics M, 0..32, or -1 for splay (floor(N/2)).</field>
      <field type="uint8_t" name="heading_mode" enum="PB_HEADING_MODE">Heading realisation.</field>
      <field type="uint8_t" name="sampled_correction">1: evaluate the law half a period ahead; 0: plain.</field>
    </message>
    <message id="13" name="PB_CFG_SAFETY">
      <description>Mission configuration part 4/7: safety limits (integers: mm, ms, mV).</description>
      <field type="int16_t" name="arena_min_x" units="mm">Arena box minimum, world frame.</field>
      <field type="int16_t" name="arena_min_y" units="mm">Arena box minimum.</field>
      <field type="int16_t" name="arena_min_z" units="mm">Arena box minimum.</field>
      <field type="int16_t" name="arena_max_x" units="mm">Arena box maximum (&gt; minimum).</field>
      <field type="int16_t" name="arena_max_y" units="mm">Arena box maximum.</field>
      <field type="int16_t" name="arena_max_z" units="mm">Arena box maximum.</field>
      <field type="uint16_t" name="mission_id">Mission this part belongs to (nonzero).</field>
      <field type="uint16_t" name="mocap_timeout_ms" units="ms">Failsafe when the last MoCap pose is older (&gt; 0).</field>
      <field type="uint16_t" name="heartbeat_timeout_ms" units="ms">Failsafe when the last ground heartbeat is older (&gt; 0).</field>
      <field type="uint16_t" name="tube_margin_mm" units="mm">Tube margin in mm (a length, not a fraction of delta): a drone in RUN lands when |e| reaches delta plus this margin.</field>
      <field type="uint16_t" name="battery_min_mv" units="mV">Refuse takeoff / land below this voltage.</field>
    </message>
    <message id="14" name="PB_CFG_START">
      <description>Mission configuration part 5/7: this agent's start pose.</description>
      <field type="float" name="start_x" units="m">Start position, world frame.</field>
      <field type="float" name="start_y" units="m">Start position, world frame.</field>
      <field type="float" name="start_heading" units="rad">Start heading, CCW from the world x axis.</field>
      <field type="uint16_t" name="mission_id">Mission this part belongs to (nonzero).</field>
    </message>
    <message id="17" name="PB_CFG_TIMING">
      <description>Mission configuration part 6/7 (since v2; run_limit_s since v3): high-level commander durations and speed, and the longest time in RUN.</description>
      <field type="float" name="takeoff_s" units="s">Take-off duration, in the PB_CFG_RANGE_HL_DURATION range.</field>
      <field type="float" name="land_s" units="s">Landing duration, in the PB_CFG_RANGE_HL_DURATION range.</field>
      <field type="float" name="goto_speed" units="m/s">Go-to-start speed, in the PB_CFG_RANGE_GOTO_SPEED range (duration = distance / speed, at least 1 s).</field>
      <field type="float" name="run_limit_s" units="s">Longest time in RUN, in the PB_CFG_RANGE_RUN_LIMIT range: the drone lands by itself after it (failsafe RUN_TIME).</field>
      <field type="uint16_t" name="mission_id">Mission this part belongs to (nonzero).</field>
    </message>
    <message id="18" name="PB_CFG_POSITIONING">
      <description>Mission configuration part 7/7 (since v4): positioning system, its failsafe bounds and the ground-link policy.</description>
      <field type="uint16_t" name="std_max_mm" units="mm">Lighthouse/Loco: estimator position std. dev. for a hover hold (twice: landing), 1..10000; 0 with MoCap.</field>
      <field type="uint16_t" name="health_timeout_ms" units="ms">Lighthouse/Loco: the system's health may be bad this long before a hover hold (twice: landing), 1..60000; with MoCap the MoCap timeout applies.</field>
      <field type="uint16_t" name="mission_id">Mission this part belongs to (nonzero).</field>
      <field type="uint8_t" name="system" enum="PB_POSITIONING">Positioning system.</field>
      <field type="uint8_t" name="ground_link" enum="PB_GROUND_LINK">Ground-link policy.</field>
      <field type="uint8_t" name="min_base_stations">Lighthouse: active base stations needed, 1..16; 0 otherwise.</field>
    </message>
    <message id="15" name="PB_CFG_COMMIT">
      <description>Use the configuration: every part of mission_id must have arrived and their CRC-32 must match. Answered by PB_CONFIG_ACK.</description>
      <field type="uint32_t" name="config_crc">CRC-32 (zlib) of the seven part payloads in part order.</field>
      <field type="uint16_t" name="mission_id">Mission to commit (nonzero).</field>
    </message>
    <message id="16" name="PB_CONFIG_ACK">
      <description>Drone to ground answer to PB_CFG_COMMIT.</description>
      <field type="uint32_t" name="config_crc">CRC-32 the drone computed over the parts it holds.</field>
      <field type="uint16_t" name="mission_id">Mission committed.</field>
      <field type="uint8_t" name="result" enum="PB_RESULT">OK, CONFIG_INCOMPLETE, CONFIG_CHECKSUM, WRONG_MISSION or CONFIG_INVALID.</field>
      <field type="uint8_t" name="detail">PB_LAW_STATUS or PB_APP_CHECK code for CONFIG_INVALID, bitmask of parts held for CONFIG_INCOMPLETE.</field>
    </message>
  </messages>
</mavlink>
