package edu.robotics.framework;

/**
 * Receives posts of a key or key prefix (event-react behaviour). Through a module's {@link Space}
 * the listener runs on the module's own thread; registered directly on an
 * {@link ICollaborationSpace} it runs on the poster's thread and must return quickly.
 */
@FunctionalInterface
public interface PostListener {
    void onPost(Post<?> post) throws Exception;
}
