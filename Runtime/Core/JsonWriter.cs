using System.Globalization;
using System.Text;

namespace GPUAnimBaker
{
    /// <summary>
    /// A small, deterministic JSON writer (two-space indent, arrays of numbers on one line).
    /// Floats are written as the shortest text that reads back as the same float.
    /// </summary>
    internal sealed class JsonWriter
    {
        readonly StringBuilder text = new StringBuilder();
        int depth;
        bool first = true;

        public override string ToString() => text.ToString();

        public JsonWriter BeginObject(string key = null) => Open(key, '{');

        public JsonWriter EndObject() => Close('}');

        public JsonWriter BeginArray(string key = null) => Open(key, '[');

        public JsonWriter EndArray() => Close(']');

        public JsonWriter Value(string key, string value)
        {
            Key(key);
            WriteString(value);
            return this;
        }

        public JsonWriter Value(string key, int value)
        {
            Key(key);
            text.Append(value.ToString(CultureInfo.InvariantCulture));
            return this;
        }

        public JsonWriter Value(string key, bool value)
        {
            Key(key);
            text.Append(value ? "true" : "false");
            return this;
        }

        public JsonWriter Value(string key, float value)
        {
            Key(key);
            text.Append(Format(value));
            return this;
        }

        /// <summary>An array of floats on one line.</summary>
        public JsonWriter Values(string key, params float[] values)
        {
            Key(key);
            text.Append('[');
            for (var i = 0; i < values.Length; i++)
            {
                if (i > 0) text.Append(", ");
                text.Append(Format(values[i]));
            }
            text.Append(']');
            return this;
        }

        /// <summary>An array of strings on one line.</summary>
        public JsonWriter Values(string key, string[] values)
        {
            Key(key);
            text.Append('[');
            for (var i = 0; i < values.Length; i++)
            {
                if (i > 0) text.Append(", ");
                WriteString(values[i]);
            }
            text.Append(']');
            return this;
        }

        /// <summary>Shortest round-trip text of a finite float; JSON has no NaN or infinity.</summary>
        public static string Format(float value)
        {
            if (float.IsNaN(value) || float.IsInfinity(value))
                throw new System.ArgumentException("JSON cannot hold " + value, nameof(value));
            return value.ToString("R", CultureInfo.InvariantCulture);
        }

        JsonWriter Open(string key, char bracket)
        {
            Key(key);
            text.Append(bracket);
            depth++;
            first = true;
            return this;
        }

        JsonWriter Close(char bracket)
        {
            depth--;
            if (!first) NewLine();
            text.Append(bracket);
            first = false;
            return this;
        }

        void Key(string key)
        {
            if (!first) text.Append(',');
            if (depth > 0) NewLine();
            first = false;
            if (key == null) return;
            WriteString(key);
            text.Append(": ");
        }

        void NewLine()
        {
            text.Append('\n');
            text.Append(' ', 2 * depth);
        }

        void WriteString(string value)
        {
            text.Append('"');
            foreach (var c in value ?? "")
            {
                switch (c)
                {
                    case '"': text.Append("\\\""); break;
                    case '\\': text.Append("\\\\"); break;
                    case '\n': text.Append("\\n"); break;
                    case '\r': text.Append("\\r"); break;
                    case '\t': text.Append("\\t"); break;
                    default:
                        if (c < 0x20) text.Append("\\u").Append(((int)c).ToString("x4", CultureInfo.InvariantCulture));
                        else text.Append(c);
                        break;
                }
            }
            text.Append('"');
        }
    }
}
