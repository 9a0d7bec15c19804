/**
 * @file peer_table.h
 * The phase beacons' peer table and their transmit schedule, pure C.
 *
 * Peer table: the last curve phase each agent reported, the tick it was
 * received, and per-peer beacon counts for the beacon-loss figure. Ages go
 * to the law (pbLawStep), which applies the core's stale-peer rule (predict
 * forward, leave out after peerTimeoutS).
 *
 * Schedule (TDMA): P2P has no collision avoidance, so beacons go out in
 * slots by agent index: a frame of PB_BEACON_FRAME_MS (25 Hz) holds N slots
 * of frame/N ms each, and agent k sends at frame origin + k slots. Drones
 * boot at different times, so the frame origin is aligned to the beacons
 * heard: the lowest-index agent heard within the last second is the time
 * reference (its slot position in its own frame is known from its index),
 * corrected by the nominal P2P latency; only lower indices are references,
 * so agent 0 free-runs. An agent k > 0 that hears no lower agent moves its
 * slot by a pseudo-random offset every frame (slotted ALOHA, so that agent
 * 0's beacons get through) for up to k seconds, then free-runs as the
 * reference of the agents above it (agent 0 silent). No two agents share a
 * slot once aligned.
 */
#ifndef PEER_TABLE_H
#define PEER_TABLE_H

#include <stdbool.h>
#include <stdint.h>

#include "phase_law.h"

/** Beacon frame: every agent beacons once per frame (25 Hz). */
#define PB_BEACON_FRAME_MS 40u
/** Nominal P2P latency the alignment corrects for (send call to receive callback). */
#define PB_BEACON_LATENCY_MS 1u
/** A time reference not heard for this long is dropped. */
#define PB_BEACON_REF_TIMEOUT_MS 1000u
/** Beacon-loss figure window. */
#define PB_BEACON_LOSS_WINDOW_MS 1000u

typedef struct {
  float phase[PB_MAX_AGENTS];       /**< rad, last reported curve phase */
  uint32_t rxTick[PB_MAX_AGENTS];   /**< ms, tick of reception */
  uint8_t heard[PB_MAX_AGENTS];     /**< 1 once a beacon arrived */
  uint8_t lastSeq[PB_MAX_AGENTS];   /**< MAVLink sequence of the last beacon */
  uint8_t seqSeen[PB_MAX_AGENTS];   /**< 1 once any beacon arrived (loss counting) */
  uint16_t received;                /**< beacons received in the current window */
  uint16_t lost;                    /**< beacons missed (sequence gaps) in the current window */
  uint8_t lossPercent;              /**< loss over the last full window, 0..100 */
  uint32_t windowStart;             /**< ms */
  int32_t nAgents;
  int32_t self;                     /**< own agent index */
  /* Schedule */
  uint32_t slotMs;                  /**< ms per slot */
  uint32_t frameMs;                 /**< ms per frame */
  uint32_t origin;                  /**< ms, a tick at which a frame starts (mod frameMs) */
  int32_t reference;                /**< index of the agent aligned to, -1 if none */
  uint32_t referenceTick;           /**< ms, last beacon from the reference */
  uint32_t nextTx;                  /**< ms, next transmit tick */
  uint32_t jitterState;             /**< LCG state for the unaligned slot jitter */
  uint32_t unalignedSince;          /**< ms, last tick the schedule was aligned */
} pbPeerTable_t;

/**
 * Set up for a swarm of nAgents with own index self, frames starting at nowMs.
 * @return false (table cleared) if nAgents or self is out of range.
 */
bool pbPeerTableInit(pbPeerTable_t* table, int32_t nAgents, int32_t self, uint32_t nowMs);

/**
 * Record a beacon from agent sender with sequence seq received at rxMs. Every
 * beacon counts for the loss figure and aligns the schedule (see the file
 * comment); only a running sender's (running = true) curve phase (rad) enters
 * the table. Beacons from self or out-of-range senders, or running ones with
 * a non-finite phase, are ignored.
 * @return true if recorded
 */
bool pbPeerTableRecord(pbPeerTable_t* table, int32_t sender, float phase, bool running, uint8_t seq,
                       uint32_t rxMs);

/**
 * Fill the law's peer list (all agents except self; never heard: age < 0).
 * @return number of entries written (N - 1), at most PB_MAX_AGENTS
 */
int32_t pbPeerTableFill(const pbPeerTable_t* table, uint32_t nowMs, pbPeer_t* peers);

/** Peers heard within timeoutMs. */
int32_t pbPeerTableFresh(const pbPeerTable_t* table, uint32_t nowMs, uint32_t timeoutMs);

/** True when a beacon is due at nowMs; advances the schedule to the next slot. */
bool pbPeerTableTxDue(pbPeerTable_t* table, uint32_t nowMs);

/** Tick of the next transmission (ms). */
uint32_t pbPeerTableNextTx(const pbPeerTable_t* table);

/** Update the loss figure's window (call once per control step). */
void pbPeerTableTick(pbPeerTable_t* table, uint32_t nowMs);

#endif /* PEER_TABLE_H */
