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

        // Statics survive entering play mode without a domain reload: start clean each time. The host
        // is HideAndDontSave, which neither the scene revert on leaving play mode nor a domain reload
        // destroys: every runner of an earlier session goes first (RunnerSessions), or each session
        // would add one more clock advance per frame.
        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.SubsystemRegistration)]
        static void ResetStatics()
        {
            RunnerSessions.Start(Resources.FindObjectsOfTypeAll<GPUAnimPlayerRunner>(), DestroyHost);
            instance = null;
            Scheduler.Clear();
            Unscaled.Clear();
            GPUAnimClock.Reset();
        }

        [RuntimeInitializeOnLoadMethod(RuntimeInitializeLoadType.BeforeSceneLoad)]
        static void Create()
        {
            instance = RunnerSessions.Ensure(instance, () =>
            {
                var host = new GameObject("GPUAnimPlayerRunner") { hideFlags = HideFlags.HideAndDontSave };
                DontDestroyOnLoad(host);
                var runner = host.AddComponent<GPUAnimPlayerRunner>();
                runner.timeScale = Time.timeScale;
                // In the Editor, leaving play mode raises Application.quitting too.
                Application.quitting += EndSession;
                return runner;
            });
        }

        static void EndSession()
        {
            Application.quitting -= EndSession;
            RunnerSessions.End(instance, DestroyHost);
            instance = null;
        }

        static void DestroyHost(GPUAnimPlayerRunner runner)
        {
            if (runner != null) DestroyImmediate(runner.gameObject);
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
