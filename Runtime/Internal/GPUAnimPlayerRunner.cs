using System.Collections.Generic;
using UnityEngine;

namespace GPUAnimBaker.Internal
{
    /// <summary>
    /// One hidden component, first in the frame: it advances <see cref="GPUAnimClock"/> (one global
    /// shader write), wakes players only when they have an event due (fade-in or fade-out done) and
    /// tells unscaled-time players when the time scale changes. Looping players cost nothing per frame.
    /// </summary>
    [AddComponentMenu("")]
    [DefaultExecutionOrder(-1000)]
    internal sealed class GPUAnimPlayerRunner : MonoBehaviour
    {
        static GPUAnimPlayerRunner instance;
        static readonly PlayerScheduler<GPUAnimPlayer> Scheduler = new PlayerScheduler<GPUAnimPlayer>();
        static readonly HashSet<GPUAnimPlayer> Unscaled = new HashSet<GPUAnimPlayer>();
        static readonly List<GPUAnimPlayer> Due = new List<GPUAnimPlayer>();
        static readonly List<GPUAnimPlayer> Notify = new List<GPUAnimPlayer>();
        float timeScale = 1f;

        // Statics survive entering play mode without a domain reload: start clean each time.
        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.SubsystemRegistration)]
        static void ResetStatics()
        {
            instance = null;
            Scheduler.Clear();
            Unscaled.Clear();
            GPUAnimClock.Reset();
        }

        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.BeforeSceneLoad)]
        static void Create()
        {
            if (instance != null) return;
            var host = new GameObject("GPUAnimPlayerRunner") { hideFlags = HideFlags.HideAndDontSave };
            DontDestroyOnLoad(host);
            instance = host.AddComponent<GPUAnimPlayerRunner>();
            instance.timeScale = Time.timeScale;
        }

        public static void Schedule(GPUAnimPlayer player, double time, bool unscaled)
        {
            Scheduler.Schedule(player, time);
            if (unscaled) Unscaled.Add(player);
            else Unscaled.Remove(player);
        }

        public static void Forget(GPUAnimPlayer player)
        {
            Scheduler.Cancel(player);
            Unscaled.Remove(player);
        }

        void Update()
        {
            GPUAnimClock.Advance(Time.deltaTime);
            var now = GPUAnimClock.Now;
            if (Time.timeScale != timeScale)
            {
                timeScale = Time.timeScale;
                Notify.Clear();
                Notify.AddRange(Unscaled);
                foreach (var player in Notify)
                    if (player != null) player.TimeScaleChanged(timeScale);
            }
            Due.Clear();
            Scheduler.TakeDue(now, Due);
            foreach (var player in Due)
                if (player != null) player.Wake(now);
        }

        void OnDestroy()
        {
            if (instance == this) instance = null;
        }
    }
}
