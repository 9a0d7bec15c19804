/**
 * @file peer_table.c
 * Peer table and TDMA beacon schedule (peer_table.h).
 */
#include "peer_table.h"

#include <string.h>

#include "pb_math.h"

#define PHASE_LIMIT 1e3f

/* Schedule the first transmit tick >= nowMs in own slot, given the frame
 * origin, and move the origin to the frame of that slot. Ticks wrap at 2^32,
 * which is not a multiple of the frame: the signed difference below is right
 * only within 2^31 ms of the origin, so the origin is kept within a frame of
 * now (a free-running agent would otherwise jump slots after 24.8 days). */
static void scheduleSlot(pbPeerTable_t* t, uint32_t nowMs) {
  const uint32_t offset = (uint32_t)t->self * t->slotMs;
  int32_t since = (int32_t)(nowMs - t->origin - offset) % (int32_t)t->frameMs;
  if (since < 0) {
    since += (int32_t)t->frameMs;
  }
  t->nextTx = (since == 0) ? nowMs : nowMs + (t->frameMs - (uint32_t)since);
  t->origin = t->nextTx - offset;
}

/* Age in ms, right across the wrap. A tick slightly ahead of nowMs (recorded
 * by the syslink task after the app task read nowMs) is age 0, not 49 days. */
#define AHEAD_TOLERANCE_MS 1000u
static uint32_t ageMs(uint32_t nowMs, uint32_t thenMs) {
  const uint32_t age = nowMs - thenMs;
  return (age > 0u - AHEAD_TOLERANCE_MS) ? 0u : age;
}

bool pbPeerTableInit(pbPeerTable_t* t, int32_t nAgents, int32_t self, uint32_t nowMs) {
  if (t == 0) {
    return false;
  }
  memset(t, 0, sizeof(*t));
  t->reference = -1;
  if (nAgents < 1 || nAgents > PB_MAX_AGENTS || self < 0 || self >= nAgents) {
    return false;
  }
  t->nAgents = nAgents;
  t->self = self;
  t->frameMs = PB_BEACON_FRAME_MS;
  if ((uint32_t)nAgents > t->frameMs) {
    t->frameMs = (uint32_t)nAgents; /* 1 ms slots: beacons below 25 Hz for N > 40 */
  }
  t->slotMs = t->frameMs / (uint32_t)nAgents;
  t->origin = nowMs;
  t->windowStart = nowMs;
  t->jitterState = ((uint32_t)self + 1u) * 2654435761u ^ nowMs;
  t->unalignedSince = nowMs;
  scheduleSlot(t, nowMs);
  return true;
}

bool pbPeerTableRecord(pbPeerTable_t* t, int32_t sender, float phase, bool running, uint8_t seq,
                       uint32_t rxMs) {
  if (t == 0 || t->nAgents < 1 || sender < 0 || sender >= t->nAgents || sender == t->self) {
    return false;
  }
  if (running && (!pbIsFinite(phase) || phase > PHASE_LIMIT || phase < -PHASE_LIMIT)) {
    return false;
  }
  if (t->seqSeen[sender]) {
    const uint8_t gap = (uint8_t)(seq - t->lastSeq[sender] - 1u);
    /* A large gap is a reboot or a long silence, not loss within the window. */
    if (gap < 64u) {
      t->lost = (uint16_t)(t->lost + gap);
    }
  }
  t->received++;
  t->seqSeen[sender] = 1;
  t->lastSeq[sender] = seq;
  if (running) {
    t->phase[sender] = phase;
    t->rxTick[sender] = rxMs;
    t->heard[sender] = 1;
  }

  /* Align to the lowest-index agent below self heard recently (alignment
   * is one-way, so two agents never chase each other's frames). */
  const bool refStale = t->reference < 0 || ageMs(rxMs, t->referenceTick) > PB_BEACON_REF_TIMEOUT_MS;
  if (sender < t->self && (refStale || sender <= t->reference)) {
    t->reference = sender;
    t->referenceTick = rxMs;
    t->origin = rxMs - PB_BEACON_LATENCY_MS - (uint32_t)sender * t->slotMs;
    scheduleSlot(t, rxMs + 1u);
  }
  return true;
}

int32_t pbPeerTableFill(const pbPeerTable_t* t, uint32_t nowMs, pbPeer_t* peers) {
  if (t == 0 || peers == 0) {
    return 0;
  }
  int32_t n = 0;
  for (int32_t j = 0; j < t->nAgents && j < PB_MAX_AGENTS; j++) {
    if (j == t->self) {
      continue;
    }
    peers[n].phase = t->phase[j];
    peers[n].ageS = t->heard[j] ? (float)ageMs(nowMs, t->rxTick[j]) * 0.001f : -1.0f;
    n++;
  }
  return n;
}

int32_t pbPeerTableFresh(const pbPeerTable_t* t, uint32_t nowMs, uint32_t timeoutMs) {
  if (t == 0) {
    return 0;
  }
  int32_t n = 0;
  for (int32_t j = 0; j < t->nAgents && j < PB_MAX_AGENTS; j++) {
    if (j != t->self && t->heard[j] && ageMs(nowMs, t->rxTick[j]) <= timeoutMs) {
      n++;
    }
  }
  return n;
}

bool pbPeerTableTxDue(pbPeerTable_t* t, uint32_t nowMs) {
  if (t == 0 || t->nAgents < 1) {
    return false;
  }
  if ((int32_t)(nowMs - t->nextTx) < 0) {
    return false;
  }
  const bool aligned = t->reference >= 0 && ageMs(nowMs, t->referenceTick) <= PB_BEACON_REF_TIMEOUT_MS;
  if (aligned) {
    t->unalignedSince = nowMs;
  }
  /* Unaligned: slotted-ALOHA jitter, for a time growing with the index; after
   * it the agent free-runs and becomes the reference of those above it. */
  if (!aligned && t->self > 0 &&
      (nowMs - t->unalignedSince) < PB_BEACON_REF_TIMEOUT_MS * (uint32_t)t->self) {
    t->jitterState = t->jitterState * 1664525u + 1013904223u;
    t->origin += (t->jitterState >> 16) % t->frameMs;
  }
  scheduleSlot(t, nowMs + 1u);
  return true;
}

uint32_t pbPeerTableNextTx(const pbPeerTable_t* t) {
  return t ? t->nextTx : 0u;
}

void pbPeerTableTick(pbPeerTable_t* t, uint32_t nowMs) {
  if (t == 0) {
    return;
  }
  if ((nowMs - t->windowStart) >= PB_BEACON_LOSS_WINDOW_MS) {
    const uint32_t total = (uint32_t)t->received + t->lost;
    t->lossPercent = (total == 0u) ? 0u : (uint8_t)((100u * t->lost) / total);
    t->received = 0;
    t->lost = 0;
    t->windowStart = nowMs;
  }
}
