/* phago.h: the whole public face of the Phago physics core.
 *
 * One world per handle. Every function validates its arguments and returns a status
 * (PHAGO_OK or a negative PHAGO_E_* code) instead of crashing; phago_last_error() then says why.
 * The state buffer layout is declared in wasm/schema/state_layout.json (docs/state-buffer.md);
 * fields are only appended; bump PHAGO_STATE_VERSION only if one ever moves. */
#ifndef PHAGO_H
#define PHAGO_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PHAGO_API_VERSION 2u /* 2 added set_quality and set_view */
#define PHAGO_STATE_MAGIC 0x47414850u /* "PHAG" read as little-endian bytes */
#define PHAGO_STATE_VERSION 1u

typedef enum phago_status {
  PHAGO_OK = 0,
  PHAGO_E_INVALID_ARGUMENT = -1, /* NaN, infinity, out of range, null pointer */
  PHAGO_E_UNKNOWN_HANDLE = -2,   /* never created, or already destroyed */
  PHAGO_E_SCENE = -3,            /* scene JSON invalid; the message names the field */
  PHAGO_E_LIMIT = -4,            /* a count, size or budget (memory, step time) beyond what the core accepts */
  PHAGO_E_INTERNAL = -5
} phago_status;

/* Input buttons, a bit set. */
#define PHAGO_BUTTON_MOVE 1u    /* crawl toward the goal (left mouse, touch hold) */
#define PHAGO_BUTTON_CONSUME 2u /* consume absorbed objects (Q) */
#define PHAGO_BUTTON_SPLIT 4u   /* divide the player's cells (Space), on the step the bit turns on */

uint32_t phago_api_version(void);

/* Builds a world from a scene (UTF-8 JSON, `length` bytes) and a seed for all randomness.
 * Returns a handle > 0, or a negative phago_status. */
int32_t phago_world_create(const char *scene_json, uint32_t length, uint32_t seed);

/* Frees the world; the handle becomes unknown. */
int32_t phago_world_destroy(int32_t world);

/* Sets the player's input, held until the next call: goal point in world units and buttons. */
int32_t phago_world_set_input(int32_t world, float goal_x, float goal_y, uint32_t buttons);

/* Advances `steps` fixed time steps (0..PHAGO_MAX_STEPS_PER_CALL) and rewrites the state buffer. */
#define PHAGO_MAX_STEPS_PER_CALL 16
int32_t phago_world_step(int32_t world, int32_t steps);

/* Re-parameterises the running world with one quality level (a level object of
 * public/quality.json as UTF-8 JSON): substeps, iterations, particle radius, link density,
 * detail distance, platelet model. Nothing is lost; invalid levels change nothing. */
int32_t phago_world_set_quality(int32_t world, const char *quality_json, uint32_t length);

/* The camera's view rectangle in world units (centre and half extents), for level of detail:
 * objects beyond the level's detail distance are simplified. Until set, all is in view. */
int32_t phago_world_set_view(int32_t world, float x, float y, float half_width, float half_height);

/* Address of the world's state buffer (32-bit words, little-endian), or 0 on error.
 * Valid until the next step or destroy; its size in bytes is header word 3 times 4. */
const uint32_t *phago_world_state(int32_t world);

/* Message for the last failed call on this thread ("" if none). */
const char *phago_last_error(void);

#ifdef __cplusplus
}
#endif

#endif
