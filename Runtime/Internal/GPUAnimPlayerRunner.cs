using System.Collections.Generic;
using UnityEngine;
using UnityEngine.SceneManagement;

namespace GPUAnimBaker.Internal
{
    /// <summary>
    /// One hidden component that wakes players only when they have an event due (fade-in or
    /// fade-out done), tells unscaled-time players when the time scale changes, and moves the
    /// players' times when a scene load restarts the shader's clock: looping players cost
    /// nothing per frame.
    /// </summary>
    [AddComponentMenu("")]
    internal sealed class GPUAnimPlayerRunner : MonoBehaviour
    {
        static GPUAnimPlayerRunner instance;
        static readonly PlayerScheduler<GPUAnimPlayer> Scheduler = new PlayerScheduler<GPUAnimPlayer>();
        static readonly HashSet<GPUAnimPlayer> Unscaled = new HashSet<GPUAnimPlayer>();
        static readonly List<GPUAnimPlayer> Due = new List<GPUAnimPlayer>();
        static readonly List<GPUAnimPlayer> Notify = new List<GPUAnimPlayer>();
        static readonly HashSet<GPUAnimPlayer> Active = new HashSet<GPUAnimPlayer>();
        float timeScale = 1f;
        float lastNow;

        /// <summary>A playing player, moved along when a scene load restarts the clock.</summary>
        public static void Register(GPUAnimPlayer player)
        {
            Active.Add(player);
            if (instance == null && Application.isPlaying) Create();
        }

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
            Active.Remove(player);
        }

        static void Create()
        {
            var host = new GameObject("GPUAnimPlayerRunner") { hideFlags = HideFlags.HideAndDontSave };
            DontDestroyOnLoad(host);
            instance = host.AddComponent<GPUAnimPlayerRunner>();
            instance.timeScale = Time.timeScale;
            instance.lastNow = Time.timeSinceLevelLoad;
            SceneManager.sceneLoaded += instance.OnSceneLoaded;
        }

        void OnSceneLoaded(Scene scene, LoadSceneMode mode)
        {
            // Time.timeSinceLevelLoad, the shader's _Time.y, starts again from 0.
            var delta = Time.timeSinceLevelLoad - lastNow;
            lastNow = Time.timeSinceLevelLoad;
            if (mode != LoadSceneMode.Single || delta >= 0f) return;
            Notify.Clear();
            Notify.AddRange(Active);
            foreach (var player in Notify)
                if (player != null) player.ShiftTime(delta);
        }

        void Update()
        {
            lastNow = Time.timeSinceLevelLoad;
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
            SceneManager.sceneLoaded -= OnSceneLoaded;
            if (instance == this) instance = null;
        }
    }
}
