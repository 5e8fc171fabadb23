using System;
using System.Collections.Generic;
using GPUAnimBaker.Editor;
using UnityEditor;
using UnityEditor.SceneManagement;
using UnityEngine;
using UnityEngine.Rendering;

namespace GPUAnimBaker.Samples.Demo
{
    /// <summary>
    /// Tools > GPU Anim Baker > Samples > Build Demo Scene: makes the demo creature (a skinned mesh
    /// with bones and a Legacy clip, built in code by <see cref="DemoCreature"/>), bakes it twice (a
    /// crowd prefab, and one with afterimage copies) and builds a scene with an instanced crowd and
    /// the six afterimage looks side by side. Everything goes into Assets/GPUAnimBakerDemo; running
    /// it again updates those assets in place.
    /// </summary>
    public static class DemoSceneBuilder
    {
        public const string MenuPath = "Tools/GPU Anim Baker/Samples/Build Demo Scene";
        public const string Folder = "Assets/GPUAnimBakerDemo";
        public const string ScenePath = Folder + "/GPUAnimBakerDemo.unity";
        const string Title = "GPU Anim Baker demo";

        [MenuItem(MenuPath)]
        static void BuildFromMenu()
        {
            if (!EditorSceneManager.SaveCurrentModifiedScenesIfUserWantsTo()) return;
            try
            {
                Build();
            }
            catch (BakeException e)
            {
                Debug.LogError("GPU Anim Baker demo: " + e.OneLine);
                EditorUtility.DisplayDialog(Title, e.OneLine, "OK");
            }
            catch (OperationCanceledException e)
            {
                Debug.Log("GPU Anim Baker demo: " + e.Message);
            }
        }

        /// <summary>Makes, bakes and lays out everything; returns the saved scene's path.</summary>
        public static string Build()
        {
            if (!AssetDatabase.IsValidFolder(Folder)) AssetDatabase.CreateFolder("Assets", "GPUAnimBakerDemo");
            var creature = new DemoCreature();
            var mesh = SaveMesh(creature, Folder + "/Creature_Mesh.asset");
            var clip = SaveClip(creature, Folder + "/Creature_" + DemoCreature.ClipName + ".anim");
            var crowdSource = SaveSource(creature, "Creature", mesh, clip, new Color(1f, 0.55f, 0.2f));
            var trailSource = SaveSource(creature, "CreatureTrail", mesh, clip, new Color(0.35f, 0.8f, 1f));
            AssetDatabase.SaveAssets();

            var crowd = GPUAnimBake.Bake(crowdSource);
            var offset = DemoLayout.TrailOffset();
            var trail = GPUAnimBake.Bake(trailSource, null, new MeshBuildSettings
            {
                Copies = DemoLayout.TrailCopies, TrailOffsetX = offset[0], TrailOffsetY = offset[1], TrailOffsetZ = offset[2]
            });
            var looks = SaveLookMaterials(trail);
            AssetDatabase.SaveAssets();
            BuildScene(crowd, trail, looks);
            return ScenePath;
        }

        static Mesh SaveMesh(DemoCreature creature, string path)
        {
            var mesh = Existing<Mesh>(path);
            var fresh = mesh == null;
            if (fresh) mesh = new Mesh();
            mesh.Clear();
            mesh.name = "Creature_Mesh";
            var vertices = new List<Vector3>();
            var normals = new List<Vector3>();
            var uvs = new List<Vector2>();
            var weights = new BoneWeight[DemoCreature.VertexCount];
            for (var i = 0; i < DemoCreature.VertexCount; i++)
            {
                vertices.Add(new Vector3(creature.Positions[i * 3], creature.Positions[i * 3 + 1], creature.Positions[i * 3 + 2]));
                normals.Add(new Vector3(creature.Normals[i * 3], creature.Normals[i * 3 + 1], creature.Normals[i * 3 + 2]));
                uvs.Add(new Vector2(creature.Uvs[i * 2], creature.Uvs[i * 2 + 1]));
                weights[i] = new BoneWeight
                {
                    boneIndex0 = creature.BoneIndex0[i], weight0 = creature.Weight0[i],
                    boneIndex1 = creature.BoneIndex1[i], weight1 = creature.Weight1[i]
                };
            }
            mesh.SetVertices(vertices);
            mesh.SetNormals(normals);
            mesh.SetUVs(0, uvs);
            mesh.SetTriangles(creature.Triangles, 0, true);
            mesh.boneWeights = weights;
            // The bones rest unrotated, so each bind pose only moves the bone's rest origin to the origin.
            var bindposes = new Matrix4x4[DemoCreature.BoneCount];
            for (var b = 0; b < bindposes.Length; b++)
            {
                var origin = creature.RestOrigin(b);
                bindposes[b] = Matrix4x4.Translate(new Vector3((float)-origin[0], (float)-origin[1], (float)-origin[2]));
            }
            mesh.bindposes = bindposes;
            if (fresh) AssetDatabase.CreateAsset(mesh, path);
            else EditorUtility.SetDirty(mesh);
            return mesh;
        }

        static AnimationClip SaveClip(DemoCreature creature, string path)
        {
            var clip = Existing<AnimationClip>(path);
            var fresh = clip == null;
            if (fresh) clip = new AnimationClip();
            clip.ClearCurves();
            clip.name = DemoCreature.ClipName;
            clip.legacy = true;
            clip.frameRate = DemoCreature.FrameRate;
            clip.wrapMode = WrapMode.Loop;
            foreach (var curve in creature.Curves())
            {
                var keys = new Keyframe[curve.Times.Length];
                for (var k = 0; k < keys.Length; k++)
                    keys[k] = new Keyframe((float)curve.Times[k], (float)curve.Values[k], (float)curve.Slopes[k], (float)curve.Slopes[k]);
                clip.SetCurve(curve.Path, typeof(Transform), curve.Property, new AnimationCurve(keys));
            }
            clip.EnsureQuaternionContinuity();
            if (fresh) AssetDatabase.CreateAsset(clip, path);
            else EditorUtility.SetDirty(clip);
            return clip;
        }

        /// <summary>Saves the skinned source prefab the bake reads: an Animation with the clip, the skinned body and the bone chain.</summary>
        static string SaveSource(DemoCreature creature, string name, Mesh mesh, AnimationClip clip, Color color)
        {
            var materialPath = Folder + "/" + name + "_Source.mat";
            var material = Existing<Material>(materialPath);
            if (material == null)
            {
                material = new Material(SourceShader());
                AssetDatabase.CreateAsset(material, materialPath);
            }
            foreach (var property in new[] { "_Color", "_BaseColor" })
                if (material.HasProperty(property)) material.SetColor(property, color);

            var path = Folder + "/" + name + ".prefab";
            Existing<GameObject>(path);
            var root = new GameObject(name);
            try
            {
                var bones = new Transform[DemoCreature.BoneCount];
                for (var b = 0; b < bones.Length; b++)
                {
                    bones[b] = new GameObject(creature.BoneNames[b]).transform;
                    var parent = creature.BoneParents[b];
                    bones[b].SetParent(parent < 0 ? root.transform : bones[parent], false);
                    bones[b].localPosition = new Vector3(creature.BoneLocalPositions[b * 3], creature.BoneLocalPositions[b * 3 + 1], creature.BoneLocalPositions[b * 3 + 2]);
                }
                var body = new GameObject("Body");
                body.transform.SetParent(root.transform, false);
                var skin = body.AddComponent<SkinnedMeshRenderer>();
                skin.sharedMesh = mesh;
                skin.bones = bones;
                skin.rootBone = bones[0];
                skin.sharedMaterial = material;
                var animation = root.AddComponent<Animation>();
                animation.AddClip(clip, clip.name);
                animation.clip = clip;
                PrefabUtility.SaveAsPrefabAsset(root, path);
            }
            finally
            {
                UnityEngine.Object.DestroyImmediate(root);
            }
            return path;
        }

        /// <summary>A copy of the afterimage bake's material per look (DemoLayout.Recipes), saved beside the sources.</summary>
        static Material[] SaveLookMaterials(GameObject trail)
        {
            var data = trail.GetComponent<GPUAnimPlayer>().Data;
            var baked = data.Materials[0];
            var recipes = DemoLayout.Recipes();
            var looks = new Material[recipes.Length];
            for (var i = 0; i < recipes.Length; i++)
            {
                var r = recipes[i];
                var path = Folder + "/CreatureTrail_Look" + (i + 1) + "_" + r.DisplayMode + ".mat";
                var material = Existing<Material>(path);
                if (material == null)
                {
                    material = new Material(baked);
                    AssetDatabase.CreateAsset(material, path);
                }
                else
                {
                    material.shader = baked.shader;
                    material.CopyPropertiesFromMaterial(baked);
                }
                GPUAnimMaterials.ApplySettings(material, new MaterialSettings { DisplayMode = r.DisplayMode, BlendMode = r.BlendMode, Precision = data.Precision });
                GPUAnimMaterials.SetAfterimageSteps(material, r.FadeStep, r.AnimStep, new Vector3(r.OffsetX, r.OffsetY, r.OffsetZ));
                EditorUtility.SetDirty(material);
                looks[i] = material;
            }
            return looks;
        }

        static void BuildScene(GameObject crowdPrefab, GameObject trailPrefab, Material[] looks)
        {
            if (AssetDatabase.LoadAssetAtPath<SceneAsset>(ScenePath) != null &&
                !EditorUtility.DisplayDialog(Title, ScenePath + " exists. Replace it with a new demo scene? (The baked assets are already updated.)", "Replace", "Keep it"))
                return;
            var scene = EditorSceneManager.NewScene(NewSceneSetup.DefaultGameObjects, NewSceneMode.Single);
            var ground = GameObject.CreatePrimitive(PrimitiveType.Plane);
            ground.name = "Ground";
            ground.transform.position = new Vector3(0f, 0f, -3f);
            ground.transform.localScale = new Vector3(2f, 1f, 1.6f);

            // The crowd: one material, so Unity draws it in instanced batches; every member starts at
            // its own point of the clip (GPUAnimPlayer's Random Start Offset) once in Play mode.
            var crowdRoot = new GameObject("Crowd (GPU instanced, random start offsets)").transform;
            foreach (var spot in DemoLayout.Crowd(10, 6, 1.4f, 20261213))
            {
                var member = (GameObject)PrefabUtility.InstantiatePrefab(crowdPrefab);
                member.transform.SetParent(crowdRoot, false);
                member.transform.localPosition = new Vector3(spot.X, 0f, spot.Z - 1.5f);
                member.transform.localRotation = Quaternion.Euler(0f, spot.YawDegrees, 0f);
                member.transform.localScale = crowdPrefab.transform.localScale * spot.Scale;
                var player = member.GetComponent<GPUAnimPlayer>();
                player.RandomStartOffset = (float)DemoCreature.ClipLength;
                Keep(member.transform, player);
            }

            // The six looks in a row in front of the crowd. The camera looks down -z, so +x is on the
            // screen's left and look 1 (at -x) on its right: numbered right to left, as in the seed's picture.
            var lookRoot = new GameObject("Afterimage looks").transform;
            var recipes = DemoLayout.Recipes();
            for (var i = 0; i < recipes.Length; i++)
            {
                var look = (GameObject)PrefabUtility.InstantiatePrefab(trailPrefab);
                look.name = recipes[i].Name;
                look.transform.SetParent(lookRoot, false);
                look.transform.localPosition = new Vector3(DemoLayout.RecipeX(i, recipes.Length, 1.6f), 0f, 2.5f);
                var renderer = look.GetComponent<MeshRenderer>();
                renderer.sharedMaterial = looks[i];
                Keep(look, look.transform, renderer);
            }

            var camera = Camera.main;
            if (camera != null)
            {
                camera.transform.position = new Vector3(0f, 3.2f, 9f);
                camera.transform.LookAt(new Vector3(0f, 0.8f, -1f));
            }
            EditorSceneManager.SaveScene(scene, ScenePath);
            Selection.activeObject = AssetDatabase.LoadAssetAtPath<SceneAsset>(ScenePath);
            Debug.Log("GPU Anim Baker demo: built " + ScenePath + "; press Play to see the crowd's random start offsets and the looks' fades.");
        }

        /// <summary>Records script changes to prefab instances as overrides, so the saved scene keeps them.</summary>
        static void Keep(params UnityEngine.Object[] changed)
        {
            foreach (var target in changed) PrefabUtility.RecordPrefabInstancePropertyModifications(target);
        }

        /// <summary>The asset of type T at path, null if there is none; throws if the path holds something else, so nothing of the user's is replaced.</summary>
        static T Existing<T>(string path) where T : UnityEngine.Object
        {
            var existing = AssetDatabase.LoadAssetAtPath<UnityEngine.Object>(path);
            if (existing == null) return null;
            var typed = existing as T;
            if (typed == null)
                throw new BakeException(path, $"holds a {existing.GetType().Name} where the demo keeps its {typeof(T).Name}; move or rename it and build the demo again");
            return typed;
        }

        /// <summary>A lit shader for the skinned source (only seen if you open its prefab): the pipeline's default, or Standard.</summary>
        static Shader SourceShader()
        {
            var pipeline = GraphicsSettings.currentRenderPipeline;
            var shader = pipeline != null ? pipeline.defaultShader : Shader.Find("Standard");
            if (shader == null)
                throw new BakeException(Folder, "found no default shader for the demo's source material; set a render pipeline asset or include the Standard shader");
            return shader;
        }
    }
}
