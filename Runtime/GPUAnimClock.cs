using GPUAnimBaker.Internal;
using UnityEngine;

namespace GPUAnimBaker
{
    /// <summary>
    /// The clock the package's shaders animate by: the global <c>_GPUAnimTime</c>, in seconds. In
    /// play mode it is scaled time that only moves forward (a scene load does not restart it, and
    /// it is the same in the Built-in RP and URP, whose <c>_Time</c> differ); in edit mode it is the
    /// Editor's time since startup. One global write per frame serves every player.
    /// </summary>
    public static class GPUAnimClock
    {
        internal static readonly int Id = Shader.PropertyToID("_GPUAnimTime");
        static double playTime;
        static double editTime;

        /// <summary>The shader's <c>_GPUAnimTime</c> this frame.</summary>
        public static double Now => Application.isPlaying ? playTime : editTime;

        /// <summary>Advances the play-mode clock by a frame's scaled time and publishes it.</summary>
        internal static void Advance(float deltaTime)
        {
            playTime += deltaTime;
            Shader.SetGlobalFloat(Id, (float)playTime);
        }

        /// <summary>Sets the edit-mode clock (the Editor calls it on each update) and publishes it.</summary>
        public static void SetEditTime(double seconds)
        {
            editTime = seconds;
            if (!Application.isPlaying) Shader.SetGlobalFloat(Id, (float)seconds);
        }

        /// <summary>Starts the play-mode clock from 0 (entering play mode, also without a domain reload).</summary>
        internal static void Reset()
        {
            playTime = 0.0;
            Shader.SetGlobalFloat(Id, 0f);
        }
    }
}
