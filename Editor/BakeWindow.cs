using System;
using System.Collections.Generic;
using UnityEditor;
using UnityEngine;

namespace GPUAnimBaker.Editor
{
    /// <summary>Tools > GPU Anim Baker > Bake Window: pick a model, choose clips and options, see the plan, bake, preview.</summary>
    sealed partial class BakeWindow : EditorWindow
    {
        [MenuItem("Tools/GPU Anim Baker/Bake Window")]
        static void Open() => GetWindow<BakeWindow>(false, "GPU Anim Baker");

        void OnEnable()
        {
            shader = ShaderDefaults.Choose(shader);
        }

        void OnGUI()
        {
            scroll = EditorGUILayout.BeginScrollView(scroll);
            var picked = (GameObject)EditorGUILayout.ObjectField("Model or prefab", source, typeof(GameObject), false);
            if (picked != source || (source != null && model == null && readError == null))
            {
                source = picked;
                Reload();
            }
            if (readError != null) EditorGUILayout.HelpBox(readError, MessageType.Error);
            if (model != null) DrawClips();
            DrawOptions();
            var request = Request();
            var planned = DrawPlan(request);
            DrawActions(request, planned);
            DrawImportRules();
            EditorGUILayout.EndScrollView();
        }

        void Reload()
        {
            model = null;
            readError = null;
            if (source == null) return;
            try
            {
                model = ModelReader.Read(source);
            }
            catch (BakeException e)
            {
                readError = e.OneLine;
            }
        }

        void DrawClips()
        {
            EditorGUILayout.LabelField("Clips", EditorStyles.boldLabel);
            var clips = model.Facts.Clips;
            if (!clips.Exists(c => c.Legacy))
            {
                EditorGUILayout.HelpBox("This model has no Legacy clip, and the bake samples Legacy clips. Normalize its import " +
                                        "settings (Animation Type: Legacy, Anim. Compression: Off); the import rules log each change.",
                    MessageType.Warning);
                var modelPath = ModelNormalizer.ModelPathOf(source);
                if (modelPath != null && GUILayout.Button("Normalize import settings"))
                {
                    Run(() => ModelNormalizer.Normalize(modelPath));
                    Reload();
                    GUIUtility.ExitGUI();
                }
            }
            foreach (var clip in clips)
            {
                var label = string.Format("{0}  ({1:0.###} s, {2:0.#} fps){3}", clip.Name, clip.Length, clip.FrameRate, clip.Legacy ? "" : "  not Legacy");
                if (!clip.Legacy)
                {
                    EditorGUILayout.LabelField(label);
                    continue;
                }
                clip.Include = EditorGUILayout.ToggleLeft(label, clip.Include);
                if (!clip.Include) continue;
                EditorGUI.indentLevel++;
                clip.Loop = EditorGUILayout.Toggle("Loop", clip.Loop);
                clip.SampleRate = Mathf.Max(0f, EditorGUILayout.FloatField("Sample rate (0 = clip's)", clip.SampleRate));
                EditorGUI.indentLevel--;
            }
        }

        void DrawOptions()
        {
            EditorGUILayout.LabelField("Maps", EditorStyles.boldLabel);
            precision = (Precision)EditorGUILayout.EnumPopup("Precision", precision);
            layout = (Layout)EditorGUILayout.EnumPopup("Layout", layout);
            maxWidth = EditorGUILayout.IntField("Max map width", maxWidth);
            maxHeight = EditorGUILayout.IntField("Max map height", maxHeight);
            // Off: a vertex more than 100 times the clip's size from the rest is refused (FarVertices).
            allowFarVertices = EditorGUILayout.Toggle("Allow far vertices", allowFarVertices);

            EditorGUILayout.LabelField("Mesh", EditorStyles.boldLabel);
            copies = EditorGUILayout.IntSlider("Afterimage copies", copies, 1, IndexFormatRule.MaxCopies);
            if (copies > 1) trailOffset = EditorGUILayout.Vector3Field("Largest _OffsetStep (bounds)", trailOffset);
            allow32BitIndices = EditorGUILayout.Toggle("Allow 32-bit indices", allow32BitIndices);
            EditorGUILayout.LabelField("Keep channels (positions come from the map; uv3 holds the vertex ids)", EditorStyles.wordWrappedMiniLabel);
            EditorGUI.indentLevel++;
            foreach (var channel in MeshChannelNames.All)
            {
                var on = EditorGUILayout.ToggleLeft(channel.ToName(), (keep & channel) != 0);
                keep = on ? keep | channel : keep & ~channel;
            }
            EditorGUI.indentLevel--;
            if ((keep & MeshChannels.Normals) != 0)
                EditorGUILayout.HelpBox("Normals are the first frame's and do not follow the animation; the unlit shaders do not read them.",
                    MessageType.Info);

            EditorGUILayout.LabelField("Output", EditorStyles.boldLabel);
            shader = (Shader)EditorGUILayout.ObjectField("Shader", shader, typeof(Shader), false);
            validationExport = EditorGUILayout.Toggle("Validation export", validationExport);
            if (validationExport)
            {
                EditorGUILayout.BeginHorizontal();
                exportRoot = EditorGUILayout.TextField("Bundle folder", ExportRoot);
                if (GUILayout.Button("Browse", GUILayout.Width(60f)))
                {
                    var picked = EditorUtility.SaveFolderPanel("Folder for validation bundles (outside Assets)", ExportRoot, "");
                    if (!string.IsNullOrEmpty(picked)) exportRoot = picked;
                }
                EditorGUILayout.EndHorizontal();
            }
            previewAfterBake = EditorGUILayout.Toggle("Preview after bake", previewAfterBake);
        }

        /// <summary>Shows the plan (or what is wrong); true when the request can be baked.</summary>
        bool DrawPlan(BakeRequest request)
        {
            if (model == null) return false;
            EditorGUILayout.LabelField("Plan", EditorStyles.boldLabel);
            try
            {
                var plan = request.Plan();
                EditorGUILayout.HelpBox(BakePlanSummary.Describe(request, plan, ModelBaker.CheckOutputs(model.Facts, plan)).TrimEnd(), MessageType.None);
                return true;
            }
            catch (BakeException e)
            {
                EditorGUILayout.HelpBox(e.OneLine, MessageType.Error);
                return false;
            }
        }

        void DrawActions(BakeRequest request, bool planned)
        {
            EditorGUI.BeginDisabledGroup(!planned);
            if (GUILayout.Button("Bake")) Bake(request);
            EditorGUI.EndDisabledGroup();
            var selected = SelectedModels();
            EditorGUI.BeginDisabledGroup(selected.Count == 0);
            if (GUILayout.Button($"Bake {selected.Count} selected model(s), every Legacy clip")) BakeBatch(request, selected);
            EditorGUI.EndDisabledGroup();
        }

        void Bake(BakeRequest request)
        {
            var job = new BakeJob
            {
                Source = model,
                Request = request,
                Shader = shader,
                ExportFolder = validationExport ? System.IO.Path.Combine(ExportRoot, OutputNames.ModelName(model.Facts.AssetPath)) : null
            };
            BakeOutcome outcome = null;
            Run(() => outcome = ModelBaker.Bake(job, (info, done) => EditorUtility.DisplayCancelableProgressBar("GPU Anim Baker", info, done)));
            if (outcome != null)
            {
                Debug.Log($"GPU Anim Baker: baked {model.Facts.AssetPath}\n{outcome.Summary}{string.Join("\n", outcome.Notes.ToArray())}", outcome.Prefab);
                if (previewAfterBake) SidePreview.Open(source, outcome.Prefab, outcome.Data);
            }
            GUIUtility.ExitGUI();
        }

        void BakeBatch(BakeRequest request, List<string> paths)
        {
            var failures = BatchBaker.BakeAll(paths, request.Maps, request.Mesh, 0f, shader, validationExport ? ExportRoot : null, false);
            EditorUtility.DisplayDialog("GPU Anim Baker",
                failures.Count == 0 ? $"Baked {paths.Count} model(s)." : string.Join("\n", failures.ToArray()), "OK");
            GUIUtility.ExitGUI();
        }

        void DrawImportRules()
        {
            showImportRules = EditorGUILayout.Foldout(showImportRules, "Import rules (" + ImportRuleSettings.Path + ")");
            if (!showImportRules) return;
            var scope = ImportRuleSettings.Load();
            EditorGUILayout.LabelField("Models in these folders, and models marked by Normalize, are kept Legacy with no compression.",
                EditorStyles.wordWrappedMiniLabel);
            foreach (var folder in scope.Folders.ToArray())
            {
                EditorGUILayout.BeginHorizontal();
                EditorGUILayout.LabelField(folder);
                if (GUILayout.Button("Remove", GUILayout.Width(70f)) && scope.RemoveFolder(folder)) ImportRuleSettings.Save(scope);
                EditorGUILayout.EndHorizontal();
            }
            var selected = Selection.activeObject != null ? AssetDatabase.GetAssetPath(Selection.activeObject) : "";
            EditorGUI.BeginDisabledGroup(!AssetDatabase.IsValidFolder(selected));
            if (GUILayout.Button("Add selected folder")) Run(() => ModelNormalizer.AddFolder(selected));
            EditorGUI.EndDisabledGroup();
            EditorGUILayout.LabelField($"{scope.MarkedModels.Count} model(s) marked");
        }

        static List<string> SelectedModels()
        {
            var paths = new List<string>();
            foreach (var selected in Selection.objects)
                if (selected is GameObject && AssetDatabase.Contains(selected)) paths.Add(AssetDatabase.GetAssetPath(selected));
            return paths;
        }

        /// <summary>Runs an action, showing a bad-input message or a cancel in a dialog.</summary>
        static void Run(Action action)
        {
            try
            {
                action();
            }
            catch (BakeException e)
            {
                EditorUtility.DisplayDialog("GPU Anim Baker", e.OneLine, "OK");
            }
            catch (OperationCanceledException e)
            {
                EditorUtility.DisplayDialog("GPU Anim Baker", e.Message, "OK");
            }
            finally
            {
                EditorUtility.ClearProgressBar();
            }
        }
    }
}
