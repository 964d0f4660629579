package edu.robotics.space.mqtt;

/** Why a received message was dropped; each is counted separately (docs/shared-space.md, "Bad messages"). */
public enum BadPayloadReason {
    /** larger than {@code space.max_payload_bytes} */
    TOO_LARGE,
    /** not UTF-8 JSON, or not a JSON object */
    NOT_JSON,
    /** a required envelope field is missing or of the wrong kind, or disagrees with the topic or the properties */
    BAD_ENVELOPE,
    /** a value type this robot does not know */
    UNKNOWN_TYPE,
    /** the value does not fit its type (missing field, not a number, out of range) */
    BAD_VALUE,
    /** the key already holds values of another type in this space */
    WRONG_TYPE_FOR_KEY,
    /** a topic under the root that is not one of the layout's */
    BAD_TOPIC
}
