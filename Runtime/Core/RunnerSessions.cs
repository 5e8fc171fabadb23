using System;
using System.Collections.Generic;

namespace GPUAnimBaker
{
    /// <summary>
    /// The rule that keeps one runner, and so one clock advance per frame, per Play session. The
    /// runner's host is HideAndDontSave: it is no part of any scene, so neither leaving Play mode (the
    /// scene revert) nor a domain reload (which only drops the statics) destroys it. Each session
    /// therefore starts by destroying every runner that survived the last one, then makes one; and a
    /// session's end destroys its own. Engine-free, so the Play-session lifecycle is tested under
    /// mono (Tests/Core/RunnerSessionsTests.cs); GPUAnimPlayerRunner is the Unity glue.
    /// </summary>
    internal static class RunnerSessions
    {
        /// <summary>
        /// At the start of a session (RuntimeInitializeLoadType.SubsystemRegistration): destroys each
        /// runner of <paramref name="survivors"/> (from earlier sessions, found however the statics were
        /// lost) and returns how many it destroyed.
        /// </summary>
        public static int Start<T>(IEnumerable<T> survivors, Action<T> destroy) where T : class
        {
            var destroyed = 0;
            foreach (var runner in new List<T>(survivors))
            {
                if (runner == null) continue;
                destroy(runner);
                destroyed++;
            }
            return destroyed;
        }

        /// <summary>The runner of the session: <paramref name="current"/>, or one made now when there is none.</summary>
        public static T Ensure<T>(T current, Func<T> create) where T : class => current ?? create();

        /// <summary>At the end of a session (leaving Play mode, quitting): destroys its runner, if any.</summary>
        public static void End<T>(T current, Action<T> destroy) where T : class
        {
            if (current != null) destroy(current);
        }
    }
}
