using System.Collections.Generic;
using UnityEngine;

namespace GPUAnimBaker.Internal
{
    /// <summary>
    /// One hidden component that wakes players only when they have an event due (fade-in or
    /// fade-out done), and tells unscaled-time players when the time scale changes: looping
    /// players cost nothing per frame.
    /// </summary>
    [AddComponentMenu("")]
    internal sealed class GPUAnimPlayerRunner : MonoBehaviour
    {
        static GPUAnimPlayerRunner instance;
        static readonly PlayerScheduler<GPUAnimPlayer> Scheduler = new PlayerScheduler<GPUAnimPlayer>();
        static readonly HashSet<GPUAnimPlayer> Unscaled = new HashSet<GPUAnimPlayer>();
        static readonly List<GPUAnimPlayer> Due = new List<GPUAnimPlayer>();
        static readonly List<GPUAnimPlayer> Notify = new List<GPUAnimPlayer>();
        float timeScale = 1f;

        public static void Schedule(GPUAnimPlayer player, double time, bool unscaled)
        {
            Scheduler.Schedule(player, time);
            if (unscaled) Unscaled.Add(player);
            if (instance == null && Application.isPlaying) Create();
        }

        public static void Forget(GPUAnimPlayer player)
        {
            Scheduler.Cancel(player);
            Unscaled.Remove(player);
        }

        static void Create()
        {
            var host = new GameObject("GPUAnimPlayerRunner") { hideFlags = HideFlags.HideAndDontSave };
            DontDestroyOnLoad(host);
            instance = host.AddComponent<GPUAnimPlayerRunner>();
            instance.timeScale = Time.timeScale;
        }

        void Update()
        {
            if (Time.timeScale != timeScale)
            {
                timeScale = Time.timeScale;
                Notify.Clear();
                Notify.AddRange(Unscaled);
                foreach (var player in Notify)
                    if (player != null) player.TimeScaleChanged(timeScale);
            }
            Due.Clear();
            Scheduler.TakeDue(Time.timeSinceLevelLoad, Due);
            foreach (var player in Due)
                if (player != null) player.Wake(Time.timeSinceLevelLoad);
        }

        void OnDestroy()
        {
            if (instance == this) instance = null;
        }
    }
}
