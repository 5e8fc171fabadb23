using System;
using GPUAnimBaker.Internal;
using UnityEngine;

namespace GPUAnimBaker
{
    /// <summary>
    /// Plays a baked GPU animation: fade-in, loop, End(), fade-out, stopped. The shader computes
    /// time and alpha; this component writes its renderers' MaterialPropertyBlock only when the
    /// state changes (play, end, a clip switch, a speed or time-scale change), never per frame,
    /// and instances of one material still batch with GPU instancing.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("GPU Anim Baker/GPU Anim Player")]
    public sealed partial class GPUAnimPlayer : MonoBehaviour
    {
        PlayerStateMachine machine;
        PlayerOptions options;
        Renderer[] renderers;
        MaterialPropertyBlock block;
        int written = -1;
        int writtenMap = -1;

        /// <summary>Raised once faded out (after End) or stopped.</summary>
        public event Action<GPUAnimPlayer> Stopped;

        public PlayerState State => machine == null ? PlayerState.Stopped : machine.State;

        public bool IsPlaying => State != PlayerState.Stopped;

        /// <summary>Seconds into the current clip's play time (before looping), as the shader sees it.</summary>
        public float PlayTime => machine == null ? 0f : (float)machine.PlayTimeAt(Now);

        /// <summary>The shaders' clock, <c>_GPUAnimTime</c>.</summary>
        static double Now => GPUAnimClock.Now;

        /// <summary>Plays <paramref name="clipName"/> (null: the clip set in the inspector), fading in.</summary>
        public void Play(string clipName = null)
        {
            var index = ClipIndex(clipName ?? clip);
            var offset = randomStartOffset > 0f ? UnityEngine.Random.Range(0f, randomStartOffset) : 0f;
            Command(m => m.Play(Now, data.Clips[index].ToPlayerClip(), offset));
        }

        /// <summary>Switches to <paramref name="clipName"/>, blending the pose (clips of one map set; otherwise a cut).</summary>
        public void CrossFade(string clipName, float duration = -1f)
        {
            var index = ClipIndex(clipName);
            Command(m => m.CrossFade(Now, data.Clips[index].ToPlayerClip(), duration < 0f ? crossFade : duration));
        }

        /// <summary>The end command: fade out, then stop.</summary>
        public void End() => Command(m => m.End(Now));

        /// <summary>Stops at once, with no fade-out.</summary>
        public void Stop()
        {
            if (machine == null || machine.State == PlayerState.Stopped) return;
            Command(m => m.Stop(Now));
            OnFadedOut();
        }

        public void Pause() => Command(m => m.Pause(Now));

        public void Resume() => Command(m => m.Resume(Now));

        void OnEnable()
        {
            if (playOnEnable && data != null && data.Clips.Length > 0) Play();
        }

        void OnDisable()
        {
            GPUAnimPlayerRunner.Forget(this);
            if (machine == null || machine.State == PlayerState.Stopped) return;
            // Hide the effect: a disabled player must not leave a loop running in the shader.
            machine.Stop(Now);
            Write(machine.Properties, machine.Clip.Map);
            written = machine.Version;
        }

        void OnValidate()
        {
            SyncOptions();
        }

        /// <summary>Inspector and property changes reach the next transition.</summary>
        void SyncOptions()
        {
            if (options == null) return;
            options.FadeIn = fadeIn;
            options.FadeOut = fadeOut;
            options.UnscaledTime = unscaledTime;
        }

        /// <summary>Forgets what was written, after the data or the renderers changed.</summary>
        void ResetWrites()
        {
            renderers = null;
            written = -1;
            writtenMap = -1;
        }

        /// <summary>Runs a command on the state machine, then writes and schedules what changed.</summary>
        void Command(Action<PlayerStateMachine> command)
        {
            if (machine == null)
            {
                if (data == null) throw new InvalidOperationException($"{name}: GPUAnimPlayer has no GPUAnimData; assign the baked data asset.");
                options = new PlayerOptions { Speed = speed };
                SyncOptions();
                machine = new PlayerStateMachine(options);
            }
            if (unscaledTime) machine.SetTimeScale(Now, Time.timeScale);
            command(machine);
            Flush();
        }

        /// <summary>Writes the properties if they changed and asks to be woken at the next event.</summary>
        internal void Flush()
        {
            if (machine.Version != written)
            {
                Write(machine.Properties, machine.Clip.Map);
                written = machine.Version;
            }
            GPUAnimPlayerRunner.Schedule(this, machine.NextEventTime, unscaledTime);
        }

        /// <summary>Called by the runner when the next event is due.</summary>
        internal void Wake(double now)
        {
            if (machine == null) return;
            if (machine.Update(now) == PlayerEvent.Stopped) OnFadedOut();
            else Flush();
        }

        /// <summary>Called by the runner when the time scale changed (unscaled-time players only).</summary>
        internal void TimeScaleChanged(float scale)
        {
            if (machine != null && machine.SetTimeScale(Now, scale)) Flush();
        }

        void OnFadedOut()
        {
            GPUAnimPlayerRunner.Forget(this);
            Stopped?.Invoke(this);
            stopped.Invoke();
            // A handler may have played the next effect on this player: then it stays.
            if (machine.State != PlayerState.Stopped) return;
            switch (stopAction)
            {
                case StopAction.Deactivate:
                    gameObject.SetActive(false);
                    break;
                case StopAction.Destroy:
                    Destroy(gameObject);
                    break;
            }
        }

        void Write(PlaybackProperties p, int map)
        {
            if (renderers == null) renderers = AnimatedRenderers();
            if (block == null) block = new MaterialPropertyBlock();
            foreach (var renderer in renderers)
            {
                // Destroyed along with the player (OnDisable while the hierarchy goes away).
                if (renderer == null) continue;
                renderer.GetPropertyBlock(block);
                GPUAnimPropertyIds.Write(block, p);
                // Per-clip layout: each clip has its own maps.
                if (map != writtenMap && map < data.Maps.Length) GPUAnimPropertyIds.WriteMaps(block, data.Maps[map]);
                renderer.SetPropertyBlock(block);
            }
            writtenMap = map;
        }

        /// <summary>The renderers under this player drawn with the package's shaders; others keep batching untouched.</summary>
        Renderer[] AnimatedRenderers()
        {
            var all = GetComponentsInChildren<Renderer>(true);
            var animated = new System.Collections.Generic.List<Renderer>(all.Length);
            foreach (var renderer in all)
            {
                var material = renderer.sharedMaterial;
                if (material != null && material.HasProperty(GPUAnimPropertyIds.AnimTime)) animated.Add(renderer);
            }
            return animated.ToArray();
        }

        int ClipIndex(string clipName)
        {
            if (data == null) throw new InvalidOperationException($"{name}: GPUAnimPlayer has no GPUAnimData; assign the baked data asset.");
            if (data.Clips.Length == 0) throw new InvalidOperationException($"{name}: {data.name} has no clips; bake at least one clip.");
            if (string.IsNullOrEmpty(clipName)) return 0;
            var index = data.IndexOf(clipName);
            if (index < 0) throw new ArgumentException($"{name}: {data.name} has no clip '{clipName}'.", nameof(clipName));
            return index;
        }
    }
}
