using UnityEditor;
using UnityEditor.SceneManagement;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>
    /// After a bake, plays the source and the baked prefab side by side in a new untitled scene (after
    /// offering to save the open one). The source is sampled every editor update; the baked one
    /// animates in its shader, so the scene views are repainted each update.
    /// </summary>
    static class SidePreview
    {
        static Animation sourceAnimation;
        static AnimationState state;

        /// <summary>Returns false when the artist cancelled saving the open scene.</summary>
        public static bool Open(GameObject source, GameObject baked, GPUAnimData data)
        {
            if (!EditorSceneManager.SaveCurrentModifiedScenesIfUserWantsTo()) return false;
            Stop();
            EditorSceneManager.NewScene(NewSceneSetup.DefaultGameObjects, NewSceneMode.Single);
            var left = (GameObject)PrefabUtility.InstantiatePrefab(source);
            var right = (GameObject)PrefabUtility.InstantiatePrefab(baked);
            var gap = data.Mesh != null ? Mathf.Max(1f, data.Mesh.bounds.size.x * 1.5f) : 2f;
            left.transform.position = new Vector3(-0.5f * gap, 0f, 0f);
            right.transform.position = new Vector3(0.5f * gap, 0f, 0f);
            Selection.activeGameObject = right;

            sourceAnimation = left.GetComponentInChildren<Animation>();
            state = sourceAnimation != null && data.Clips.Length > 0 ? sourceAnimation[data.Clips[0].Name] : null;
            if (state == null) return true;
            state.enabled = true;
            state.weight = 1f;
            state.wrapMode = data.Clips[0].Loop ? WrapMode.Loop : WrapMode.ClampForever;
            EditorApplication.update += Tick;
            return true;
        }

        static void Tick()
        {
            // The preview scene was closed or the object deleted.
            if (sourceAnimation == null || state == null)
            {
                Stop();
                return;
            }
            // The same clock the baked side plays by (its material starts at time 0), so both stay in phase.
            state.time = (float)GPUAnimClock.Now;
            sourceAnimation.Sample();
            SceneView.RepaintAll();
        }

        static void Stop()
        {
            EditorApplication.update -= Tick;
            sourceAnimation = null;
            state = null;
        }
    }
}
