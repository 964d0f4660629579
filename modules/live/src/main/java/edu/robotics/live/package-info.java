/**
 * The live server: the running robot over the Foxglove WebSocket protocol ({@code foxglove.websocket.v1},
 * docs/live.md), for Foxglove and Lichtblick. {@link edu.robotics.live.LiveServer} is the entry
 * point; the channels and message bytes are the flight recorder's
 * ({@link edu.robotics.recording.ChannelCatalogue}), services and parameters go through the runtime's
 * {@link edu.robotics.framework.runtime.LiveControls}.
 */
package edu.robotics.live;
