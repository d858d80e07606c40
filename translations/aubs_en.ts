<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>AudioDecoder</name>
    <message>
        <source>audio stream %1: cannot set up its decoder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio stream %1: cannot open the %2 decoder (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>has no audio stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>has no audio stream %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio stream %1: this build of FFmpeg has no decoder for %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio stream %1: sample rate %2 Hz; expected 1 to %3 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio stream %1: %2 channels; expected 1 to %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio stream %1: the channel count changes from %2 to %3 mid-stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio stream %1: the sample rate changes from %2 to %3 Hz mid-stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio stream %1: cannot convert its samples to float</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio stream %1: sample conversion failed (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no such file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a media file FFmpeg can open (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot read the stream headers (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>more than 4 GiB of samples: a WAV file cannot hold them; write a part of the stream instead</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs</name>
    <message>
        <source>&apos;%1&apos; (column %2) and &apos;%3&apos; (column %4) are the same blend shape %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no ARKit blend-shape name among %1 names (first: &apos;%2&apos;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 blend shapes and %2 rotations mapped to canonical names</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unmapped names left out: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ignored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>blend shapes absent from the file: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>column &apos;%1&apos; appears twice (columns %2 and %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time %1 s is earlier than the previous row&apos;s %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no data rows after the header</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, leading index column skipped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rows with empty or nan cells marked invalid (NaN)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timestamps from column &apos;%1&apos;; measured rate %2 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no time column: %1 Hz given by the caller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no time column: %1 Hz assumed (%2; override with the rate option)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plain blend-shape CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the paper&apos;s nominal ARKit rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MediaPipe blend-shape CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a webcam&apos;s usual rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the track has no ARKit blend-shape channel to write</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>blend shapes absent from the track written as 0: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rotations absent from the track written as 0: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the track has no rate: Live Link Face timecodes need one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timecode rate %1 fps for a track at %2 Hz (timecodes count whole frames per second)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 NaN values in valid samples written as empty cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 invalid samples written with their values (the paper&apos;s layout cannot mark them)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 NaN values written as empty cells</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>holds NUL bytes: a binary file, not delimited text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty file: expected a header row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a finite number in column &apos;%1&apos;, found &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected %1 fields as in the header, found more</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected %1 fields as in the header, found %2: truncated row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a number in column &apos;%1&apos;, found &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a NumPy .npy file (no \x93NUMPY magic)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>truncated .npy header</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>.npy format version %1 is not supported (1 to 3 are)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>truncated .npy header: %1 bytes announced, %2 present</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>.npy header lacks descr, fortran_order or shape: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>.npy shape &apos;(%1)&apos; is not a tuple of sizes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an array of N x 52 blend shapes, found shape (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected float32 or float64 values (&apos;&lt;f4&apos;, &apos;&lt;f8&apos;), found dtype &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown byte order in dtype &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>truncated: shape (%1, %2) of %3 needs %4 bytes of data, the file has %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EmoTalk .npy, %1 x %2 %3%4, alphabetical ARKit order reordered to canonical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (Fortran order)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rate %1 Hz given by the caller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rate %1 Hz (EmoTalk&apos;s output rate; the file has no time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples with NaN or infinite values marked invalid (NaN)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>file of %1 bytes is larger than the %2 bytes this format may have</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>file of %1 bytes does not fit in the %2 bytes of memory available</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>read error: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rows x %2 columns need %3 MB, more than the %4 MB of memory available</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a video, not a track (probe it with probeVideo)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a timecode table (Filename, Timecode), not a track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown format</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>invalid JSON: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a list of frames (or {&quot;frames&quot;: [...]}) of MediaPipe blend-shape results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no frame holds blend-shape categories ({&quot;categoryName&quot;: ..., &quot;score&quot;: ...})</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1 is not a JSON object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1: timestamp %2 s is earlier than the previous frame&apos;s %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1: category &apos;%2&apos; has no numeric score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 frames have a timestamp: expected all or none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MediaPipe blend-shape JSON, %1 frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 frames without a face marked invalid (NaN)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 frames lacking some categories marked invalid (missing ones NaN)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timestamps from the frames; measured rate %1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frames carry no timestamps: %1 Hz assumed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an Audio2Face export object with &apos;facsNames&apos; and &apos;weightMat&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>numPoses is %1 but facsNames lists %2 names</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>numFrames is %1 but weightMat has %2 rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a positive &apos;exportFps&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>weightMat row %1 has %2 values, expected numPoses = %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>weightMat row %1, pose %2 (&apos;%3&apos;): expected a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audio2Face JSON export, %1 frames x %2 poses at exportFps %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a JSON object: %1 at byte %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no &apos;Timecode&apos; column: not a Live Link Face CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a date-time YYYY-MM-DD HH:MM:SS.ffffff in column &apos;Timecode&apos; like the first row, found &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a timecode HH:MM:SS:FF.sss in column &apos;Timecode&apos;, found &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a non-negative whole number in column &apos;%1&apos;, found &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live Link Face CSV, header &apos;%1&apos;%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>without a count column</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rows with %2 = 0 (tracking lost) marked invalid, values NaN</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rows with missing values marked invalid (missing cells are NaN)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>date-time is earlier than the previous row&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>date-time timecodes (the paper&apos;s preprocessed layout); measured %1 Hz, nominal %2 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timecode rate %1 fps from %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame number %1 is above any timecode rate (at most 120 fps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; uncertain: the take is shorter than one second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timecode is earlier than the previous row&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timecode wraps past midnight %1 time(s): continued on the next day</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rows step %1 timecode frames: %2 samples/s on a %3 fps timecode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>measured rate %1 Hz ((N - 1) / span)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>starts at timecode %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nominal rate %1 Hz given by the caller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no &apos;timestamp&apos; column (nor &apos;face&apos; of single-image output): not an OpenFace CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>columns &apos;%1&apos; and &apos;%2&apos; are the same action unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>single-image output: one row per detected face, no timestamps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timestamp %1 s is earlier than the previous row&apos;s %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;, &apos; separator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;,&apos; separator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>2018 header (no face_id, no gaze_angle)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>current header</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenFace CSV, %1; %2 AU columns, %3 channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples with success = 0 marked invalid (values kept)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples with confidence below %2 marked invalid (values kept)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples with empty or nan cells marked invalid (NaN)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 rows of other faces than face_id %2 skipped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nominal rate %1 Hz measured from the timestamps as (N - 1) / span</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a rate above any face camera&apos;s: the timestamps may count frames of an image sequence, not seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected the header Filename,Timecode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected %1 fields as in the header, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a timecode HH:MM:SS:FF, found &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open: no such file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenCV&apos;s FFmpeg backend cannot open this file as a video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the video reports no frame rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the video reports no frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no X display (DISPLAY is not set): VTK on this system renders through GLX only; run under xvfb-run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the X display %1 cannot be opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not an `aubs agree --json` output (expected &quot;frames&quot; and a &quot;labels&quot; array)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only the channels asked for were read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only the channels asked for were read: %1 columns skipped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no such file or folder (expected an .eaf file or a folder of them)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no tier &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no annotations for recording %1 (expected %1.eaf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1; the file has the tiers: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>text after the closing quote of field %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the quote opened in field %1 is never closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; in column &apos;%2&apos; is outside float32 range (magnitude at most 3.4e38)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unrecognised format: expected an OpenFace, Live Link Face, blend-shape CSV, EmoTalk .npy, MediaPipe or Audio2Face file, or a raw Live Link Face capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is a device, not a file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the pipe (FIFO) gave no data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a whole number (%1), found &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected KIND,index,timestamp,timescale,... (at least 4 fields), found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected blend-shape row index %1, found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected the timescale %1 of the first row (a positive number), found %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timestamp is earlier than the previous row&apos;s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>take.json ignored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame_log.csv ignored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no positive &apos;videoTargetFrameRate&apos;: timecode rate inferred</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ignored: its %2 fps has no frame number %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>timecode rate %1 fps inferred from the largest frame number %2%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (no take.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>row times from the host clock in %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ignored: %2 blend-shape lines for %3 rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the container promises %1 frames but none can be read: the file is damaged or truncated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the container promises %1 frames but only the first %2 can be read: the file is truncated</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AgreementView</name>
    <message>
        <source>OpenFace intensity (0-5) from which an AU counts as present</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coding:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>against</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The coding tier taken as the reference (precision and recall count against it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An OpenFace track (AU presence, or intensity at the threshold) or a second coder&apos;s tier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AU / label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kappa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>precision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>events ref.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>events other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>matched</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|onset| s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|offset| s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: OpenFace presence (AUxx_c)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: OpenFace intensity (AUxx_r ≥ threshold)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tier %1 (second coder)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a coding tier (e.g. New FACS tier) to compare.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to compare with: load an OpenFace CSV or add a second tier.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The compared tier no longer exists.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 frames compared</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, %1 OpenFace frames left out (tracking failed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>. Kappa: Cohen&apos;s, frame by frame; precision and recall take the coding as truth; onset/offset: mean error of matched events.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AnnotationList</name>
    <message>
        <source>Search tiers, labels and text</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AnnotationPanel</name>
    <message>
        <source>New tier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New point tier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New FACS tier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coder or tier name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FACS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The label new annotations get (drag in a row, or Enter to start and end one while playing). A vocabulary entry&apos;s key does the same with its label.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import ELAN…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import ELAN file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ELAN files (*.eaf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export ELAN…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export ELAN file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export table…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export annotations as a table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tab-delimited text (*.txt *.tsv);;CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (key %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New FACS tier %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imported %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imported %1. %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1. %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Agreement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vocabulary…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The current tier&apos;s labels, their keys and colours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vocabulary of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Vocabulary %1: %n label(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Add a tier first: a vocabulary belongs to a tier.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AnnotationTableModel</name>
    <message>
        <source>Tier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Text</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AnnotationTracksView</name>
    <message>
        <source>No annotation tiers: add one with the toolbar, or import an ELAN file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FACS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>points</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AtomicWrite</name>
    <message>
        <source>unknown error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is a folder, not a file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is read-only (mode %1): not replaced</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is also an input (%1): an output never replaces an input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is a file inside the input folder %1: an output never replaces an input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is or shares an input folder (%1): its files could replace inputs; choose a folder apart from the inputs</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AudioPanel</name>
    <message>
        <source>Mute</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the waveform shows the first %1 hours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no video with audio in the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>has no audio stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Silent: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the audio ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reading the audio ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Hz, %2 s, starts %3 ms after the video</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AudioPlayer</name>
    <message>
        <source>no audio output device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no audio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>muted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>muted: speed outside %1x-%2x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the audio device cannot play %1 Hz float</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AvatarPanel</name>
    <message>
        <source>Front</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Three-quarter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error overlay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each prediction coloured by its per-vertex distance from the ground truth (blue 0, red the largest)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This avatar has no %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Avatar…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show another glTF avatar (.glb, .gltf): a head or a full-body figure, framed on its face</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open an avatar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>glTF avatars (*.glb *.gltf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whole figure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame the whole avatar instead of its face</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::AvatarView</name>
    <message>
        <source>%1: error vs %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::ChannelList</name>
    <message>
        <source>Eyes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Brows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jaw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mouth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cheeks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tongue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Head</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter channels (e.g. smile, AU12, Left)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check channels to plot them, or drag them onto a plot to overlay them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All 52</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show every ARKit blend shape as small multiples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::CurvesWidget</name>
    <message>
        <source>&lt;small&gt;shaded: error against ground truth&lt;/small&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shade the error against ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit the whole recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove overlays from %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hide %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 − ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set cursor A here (Shift+click)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set cursor B here (Ctrl+click)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear the A/B cursors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show prediction − ground truth on %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::DatasetModel</name>
    <message>
        <source>Participant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::DatasetPanel</name>
    <message>
        <source>All participants</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All volumes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All scripts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open folder…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A folder holding the ground-truth folder and prediction folders (files named _pred_&lt;key&gt;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground truth…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add predictions…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reload</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper: frames by index, truncated to the shorter file. Time: predictions interpolated at the ground truth&apos;s times.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter by key or prediction…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Double-click a recording to open it in the studio.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Problem</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Problems</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scored %1 of %2 recordings…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the ground-truth folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a prediction folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Finding and pairing files…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground truth without prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: predictions without ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Names the key pattern does not match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys found twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not be read</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>, %n file(s) could not be read</source>
        <translation>
            <numerusform>, %n file could not be read</numerusform>
            <numerusform>, %n files could not be read</numerusform>
        </translation>
    </message>
    <message>
        <source>Cancelled: %1 of %2 recordings scored%3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n recording(s) paired, scored in %1 s%2.</source>
        <translation>
            <numerusform>%n recording paired, scored in %1 s%2.</numerusform>
            <numerusform>%n recordings paired, scored in %1 s%2.</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing loaded: see Problems.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Problems (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1, mean of %n shown recording(s): %2</source>
        <translation>
            <numerusform>%1, mean of %n shown recording: %2</numerusform>
            <numerusform>%1, mean of %n shown recordings: %2</numerusform>
        </translation>
    </message>
    <message>
        <source>No data set: open a folder, or choose the ground truth and prediction folders.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground truth: %1
Predictions: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not be opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a data set folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground-truth folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prediction folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::DatasetRecording</name>
    <message>
        <source>ground truth</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::DatasetSources</name>
    <message>
        <source>no such folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected one ground-truth folder and prediction folders (files named _pred_&lt;key&gt;) beside it; found %1 ground-truth and %2 prediction folders. Choose the folders one by one instead.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::LabelMetricsModel</name>
    <message>
        <source>Prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::LagPanel</name>
    <message>
        <source>paper: the paper&apos;s raw cross-correlation on frame indices; ncc: a correlation coefficient per lag; ncc-time: ncc on the timestamps (different rates)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The blend-shape track&apos;s offset on the clock, in seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Estimate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Estimate the lag with the chosen method (Ctrl+E)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set the estimated offset on the blend-shape track (Ctrl+Return); undoable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AU track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Blend-shape track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>[ ] one frame, Shift+[ ] 1 ms, or drag the blend-shape curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>clock time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>correlation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The chosen tracks have none of the channel pairs (e.g. AU26_r in the AU track and jawOpen in the blend-shape track).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 / 5 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2), drag to shift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No estimate yet: press Estimate (Ctrl+E).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose an AU track, a blend-shape track and a channel pair first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown method %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not estimate the lag: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max lag %1 frames at %2 Hz (refined %3) · delay %4 s · offset %5 s · peak NCC %6 · peak ratio %7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no other peak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lag (frames)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>peak at %1 frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lag (frames at %1 Hz; %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to apply: estimate the lag first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a blend-shape track first.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::LivePanel</name>
    <message>
        <source>Address to listen on: 0.0.0.0 for every IPv4 address, :: for IPv6 too, 127.0.0.1 for this machine only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Listen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>take folder (created; default: a new folder in Documents/aubs-takes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera: /dev/video0, a video file as a stand-in, or empty for none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>microphone</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record the default audio input beside the take.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Subject</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Packets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Repeated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Out of order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>phone %1 (%2) from %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unfinished take recovered: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped listening</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an IPv4 or IPv6 address</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>listening on %1 port %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording without the camera: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording without the microphone: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording into %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio: %1 s in %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>take stopped: no sample arrived</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>take added to the session, its project saved as %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop listening</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop (%1 rows)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (silent)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 datagrams, none refused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 datagrams, %2 refused; last: %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::MetricHeader</name>
    <message>
        <source>RMSE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cosine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Precision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recall</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::MetricsPanel</name>
    <message>
        <source>Paper: frames by index</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time: on the clock, offsets applied</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper mode pairs frames by index and truncates to the shorter track, as the paper&apos;s code; time mode interpolates each prediction at the ground truth&apos;s times.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only inside</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>everywhere except</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Score only where a tier (or one of its labels) holds, or everywhere except there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Annotations:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper&apos;s recording-level metrics over all frames and shapes pooled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scored outside %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scored inside %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none: the whole recording)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::MicrophoneRecorder</name>
    <message>
        <source>cannot create the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no microphone (no audio input device)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the microphone %1 records no 16-bit PCM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the microphone %1 does not start (error %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write: %2; audio stopped, the take goes on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the microphone failed (error %1): audio stopped, the take goes on</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::ModelPanel</name>
    <message>
        <source>Baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The built-in FACS-to-ARKit linear mapping (needs no training)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load model…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A PyTorch checkpoint (.pth) of the paper&apos;s code or a .aubsmodel manifest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw input (skip the moving average)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The paper&apos;s models were trained on a 6-frame moving average of the AU intensities</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predict current recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predict folder…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the model on every OpenFace CSV of a folder and write _pred_&lt;key&gt;.csv files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model: &lt;b&gt;%1&lt;/b&gt; (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adds the prediction as a track of this recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording has no OpenFace AU track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Models (*.pth *.aubsmodel *.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicting with %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 frames in %3 ms (%4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder of OpenFace CSV files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder for the predictions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predict folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 holds no CSV file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 of %3 files (%4 frames) in %5 s, inference %6 s%7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 files failed:
%2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::Project</name>
    <message>
        <source>missing file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>re-timed to %1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a format the studio reads (OpenFace or Live Link Face CSV, blend-shape CSV, .npy, MediaPipe, Audio2Face JSON or a video)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not an aubs project: expected &quot;format&quot;: &quot;aubs-project&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>project schema version %1 is not supported (this studio reads 1 to %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;tracks&quot; must be an array</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>track %1: expected an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>track %1: &quot;path&quot; is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>file not found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>invalid JSON at byte %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not an aubs project: expected a JSON object</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::RecordingEvaluation</name>
    <message>
        <source>No ground-truth track: add one (or set a track&apos;s role to ground truth).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No prediction track to compare with the ground truth.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The annotation selection (%1) leaves no time to score.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::RecoveryStore</name>
    <message>
        <source>not a readable recovery file (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the recovery folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot take the recovery lock</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::Roles</name>
    <message>
        <source>AU input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::Session</name>
    <message>
        <source>Change offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no track %1 (the recording has %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The track &quot;%1&quot; has neither data nor a video.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add track &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove track &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An offset must be a finite number of seconds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A track name cannot be empty.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename track to &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only a video can have the video role.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change role of &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot; has no samples to re-time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A rate must be between 0 and 1000 Hz (got %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set rate of &quot;%1&quot; to %2 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The replacement has neither data nor a video.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replace data of &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::ShapeMetricsModel</name>
    <message>
        <source>Blend shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pearson r</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::SpanReadout</name>
    <message>
        <source>curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Metrics of the span A–B (time mode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pooled</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::TimelineView</name>
    <message>
        <source>Drag to scrub. Shift+drag on the ruler: loop range. Ctrl+drag a track: shift it in time. Right-click a track for its offset, rate and file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drop face videos, OpenFace or Live Link Face files here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (missing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1%2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Locate file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set offset…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set rate…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replace file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot change the track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Offset of &quot;%1&quot; on the clock (seconds; positive: later):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample rate of &quot;%1&quot; (Hz); samples are re-timed to i / rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Locate &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::TimelineWidget</name>
    <message>
        <source>%1 s · frame %2 (%3 fps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to start (Home)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One frame back (Left)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play / pause (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One frame forward (Right)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to end (End)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop the range selected with Shift+drag on the ruler (click again to clear)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1×</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::TrainingPanel</name>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>corrected pairs (aubs lag --export-aligned DIR)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder of corrected pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the paper&apos;s (random_split, seed 42)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>by participant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>custom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preset (Table 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hidden</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>batch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>patience</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>epochs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Network</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lr</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>scheduler</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MODEL.pth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>epoch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>loss (summed over a batch)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>train</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>per batch (smoothed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>best epoch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A training is running.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the data folder and the output first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the data…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled; the last finished epoch is kept in %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done: epoch %1 kept; test (%2 recordings) R² %3, RMSE %4, precision %5, recall %6. Wrote %7.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled while reading the data.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused (between batches).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Epoch %1 of at most %2: train %3, validation %4, best epoch %5; at most %6 s left (early stopping may end sooner).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::VideoOutput</name>
    <message>
        <source>no video encoder (avc1, mp4v, MJPG) could open the file for writing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write: the finished video holds %1 of the %2 frames written (the disk may be full)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::VideoWidget</name>
    <message>
        <source>No video: drop an mp4, mkv, avi, wmv or mov file here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The video starts in %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The video has ended</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1 / %2 · %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>≈ frame %1 / %2 · %3 s, decoding the exact frame</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::VocabularyEditor</name>
    <message>
        <source>Vocabulary of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vocabulary &quot;%1&quot;. Labels still used by annotations must stay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vocabulary &quot;%1&quot;, shared with %2: they change too. Labels still used by annotations must stay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour (#rrggbb)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Description</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add entry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A vocabulary needs at least one entry.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1 has no label.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1: the label &quot;%2&quot; is there twice.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1: a key is one letter or digit, not &quot;%2&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1: the key &quot;%2&quot; is already taken.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row %1: the colour &quot;%2&quot; is not #rrggbb.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::VtkGlWidget</name>
    <message>
        <source>The %1 platform cannot show OpenGL widgets: the avatar is not drawn here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenGL is not available here (platform %1): the avatar cannot be drawn.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenGL %1.%2 is too old for the avatar view (3.2 is needed).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenGL is not available here: the avatar cannot be drawn.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::align</name>
    <message>
        <source>no column &apos;%1&apos;; expected the lag table of `aubs lag --out` (max_lag, delay_ms, max_corr, ...)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a number in column &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::annotation::AnnotationDocument</name>
    <message>
        <source>Annotation times must be finite numbers.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An annotation cannot end (%1 s) before it starts (%2 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; holds points: start and end must be equal.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; holds intervals: an annotation needs a duration.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An apex must lie between onset and offset of a FACS event.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Intensity is one of FACS&apos;s letters A-E, on FACS tiers only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An annotation&apos;s value must be a finite number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not in the vocabulary &apos;%2&apos; of tier &apos;%3&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A tier needs a name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A tier named &apos;%1&apos; exists already.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no vocabulary &apos;%1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add tier %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; depends on &apos;%2&apos;: remove it first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove tier %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename tier %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; uses &apos;%2&apos;, which vocabulary &apos;%3&apos; lacks.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set vocabulary of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A vocabulary needs an id.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; uses &apos;%2&apos;: the vocabulary must keep it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit vocabulary %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add annotation %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; has no annotation %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove annotation %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit annotation %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier names must be unique and not empty (&apos;%1&apos;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; refers to a missing vocabulary &apos;%2&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replace annotations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no tier named &apos;%1&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::annotation::Eaf</name>
    <message>
        <source>expected an XML document</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected ANNOTATION_DOCUMENT as the root element, found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 needs the attribute %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Element %1 is not part of EAF 3.0; it was kept as it is.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TIME_UNITS must be milliseconds, PAL-frames or NTSC-frames, not &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Times were given in %1; the studio writes milliseconds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 must be a whole number, not &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TIME_ORDER holds TIME_SLOT elements only, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time slot %1 is defined twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TIER holds ANNOTATION elements only, not %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected ALIGNABLE_ANNOTATION or REF_ANNOTATION, found %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 attribute of single annotations is not kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The EXT_REF of controlled vocabularies is not kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vocabulary %1 has values in several languages; only %2 is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 time slots had no time value; they were placed evenly between their aligned neighbours and are written back aligned.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation id %1 is used twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the PREVIOUS_ANNOTATION chain of annotation %1 is broken</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation %1 refers to an unknown time slot %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation %1 ends before it starts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation %1 refers to an unknown annotation %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation %1 refers to itself through its parents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>annotation %1 on tier %2 must hold a number, not &apos;%3&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tier %1 refers to an unknown linguistic type %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>linguistic type %1 refers to an unknown vocabulary %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tier id %1 is used twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EAF stores whole milliseconds: finer times were rounded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tier &apos;%1&apos; is bound to vocabulary &apos;%2&apos;, which the annotations do not hold: written without it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Annotations of symbolic tier %1 outside any annotation of %2 were left out.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TIME_VALUE %1 is outside 0 to %2 time units (7 days)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::Commands</name>
    <message>
        <source>agreement per AU: a FACS coding vs OpenFace, or two coders (kappa, F1, onset/offset)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>automatic annotation tiers to .eaf, .eaf to ELAN-style TSV/CSV, .eaf summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>per-frame SSIM/PSNR and difference boxes of two videos</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>write a blend-shape track as Live Link Face or the paper&apos;s CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predict blend shapes from OpenFace AUs (GRU checkpoint, manifest or baseline)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>what a file is and holds: format, channels, samples, rate, duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lag between OpenFace AUs and ARKit blend shapes (the paper&apos;s method and better ones)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>combine shard outputs of `aubs metrics --shard` into one result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the paper&apos;s metrics (RMSE, R2, precision, recall) of predictions vs ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>render the avatar offscreen from a track or weights (PNG, folder, video)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>comparison report (HTML + PDF) with plots, tables and provenance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>render the avatar offscreen (not built in: headless build)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>speech loudness (RMS, EBU R128) and voice activity of a video&apos;s audio; decoded WAV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live Link Face stream: replay a capture, record a take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the paper&apos;s train/validation/test split of a data set (PyTorch&apos;s, exactly)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>train the paper&apos;s GRUNetPack (PyTorch-exact) and evaluate it on the test split</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::Main</name>
    <message>
        <source>Usage: aubs &lt;command&gt; [options]

aubs-studio&apos;s command line: inspect, convert, align and measure facial
action-unit and ARKit blend-shape data.

Commands:
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
`aubs &lt;command&gt; --help` describes each command.
Exit codes: 0 success, 1 internal failure, 2 bad input or usage.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs: unknown command &apos;%1&apos; (see aubs --help)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::Support</name>
    <message>
        <source>--shard expects K/N with 1 &lt;= K &lt;= N &lt;= 100000, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: expected a number in %2, got %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::agree</name>
    <message>
        <source>no tier named &apos;%1&apos; (the file has: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reference: %1   other: %2   frames: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (%1 skipped: tracking failed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kappa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>prec</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>matched</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|onset| s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|offset| s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ELAN file holding the reference coding.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The reference tier (FACS labels such as AU12, 12 or 12C).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare with this OpenFace CSV (AUxx_c presence by default).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With --openface: present where AUxx_r &gt;= X instead of AUxx_c.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compare with a second coder&apos;s tier in this ELAN file (default: --eaf).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The second coder&apos;s tier.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames per second: the frame grid for two coders (default 30); with --openface, overrides the CSV&apos;s rate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print a JSON object instead of the table.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Agreement per action unit (or label): frame-wise Cohen&apos;s kappa, precision, recall and F1 with the first tier as reference, and event-level onset/offset errors of events matched by overlap. Either a coding tier against OpenFace (--openface), or two coders&apos; tiers (--tier2, optionally in --eaf2). See docs/annotation.md.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--eaf and --tier are required</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give either --openface or --tier2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--threshold applies to --openface only</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::annotate</name>
    <message>
        <source>auto needs --out FILE.eaf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--prediction and --ground-truth go together</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give --openface, --tracking, or --prediction with --ground-truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenFace tracking lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tracking lost: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 annotations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>export needs --eaf FILE and --out FILE (.tsv, .txt or .csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>info needs --eaf FILE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>media %1 (%2), offset %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tier %1 [%2]%3: %4 annotations, %5 labels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, vocabulary %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto, export or info</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: the .eaf to write; export: the .tsv/.txt (tab) or .csv to write.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: OpenFace CSV for AU presence events and tracking loss.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: shortest AU event kept, seconds (default 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: any track file whose invalid samples become a tier.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: a predicted blend-shape track ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>... and its ground truth: marks where the error is large.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: per-frame mean absolute error above which to mark (default 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto: the video the tiers belong to (written as the media descriptor).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>export, info: the ELAN file to read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>export: frames per second of the frame columns (default 30).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>export: the tiers to export, comma-separated (default all).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>info: print a JSON object.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Annotation files. &apos;auto&apos; writes automatic tiers (OpenFace AU events, tracking loss, large prediction errors) to an ELAN .eaf for a coder to correct; &apos;export&apos; writes an .eaf&apos;s tiers as ELAN-style tab-delimited text with times in seconds and frames; &apos;info&apos; lists an .eaf&apos;s tiers. See docs/annotation.md.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give one action: auto, export or info</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown action &apos;%1&apos; (auto, export or info)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::audio</name>
    <message>
        <source>--%1 needs a level in dBFS between -120 and 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The video or audio file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The container&apos;s audio stream index (default: FFmpeg&apos;s best).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write time,rms_dbfs,momentary_lufs per 10 ms frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the voice activity as the tier &quot;speech&quot;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the decoded stream as 32-bit float WAV.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voice activity onset level (default: from the file).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Voice activity release level (default: onset - 6 dB).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print the summary as JSON.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measures the audio stream of FILE: overall RMS and peak level (dBFS), EBU R128 integrated loudness
(LUFS) and loudness range (LU), and voice activity (energy with hysteresis). Times are on the
recording&apos;s clock: the stream&apos;s start relative to the video&apos;s first frame is added.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no --in FILE given (see --help)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--stream needs a stream index &gt;= 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>seconds measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  stream %1: %2, %3 Hz, %4 channels, %5 s, %6 ms after the video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  level    RMS %1 dBFS, peak %2 dBFS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  R128     %1 LUFS integrated, range %2 LU</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  speech   %1 s in %2 intervals, %3 dBFS (onset %4, release %5 dBFS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs audio: %1: %2 damaged packets skipped</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::convert</name>
    <message>
        <source>Blend-shape track to read (any readable format).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV file to write (replaced atomically).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output layout: livelinkface (Timecode, BlendShapeCount, 61 channels; the default) or plain (the paper&apos;s 52 PascalCase columns, no time).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read IN as this format instead of detecting it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nominal rate of IN in Hz, for inputs without one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Converts a blend-shape track (Live Link Face, plain CSV, EmoTalk .npy, MediaPipe, Audio2Face)
to a Live Link Face CSV or to the paper&apos;s 52-column CSV. Channels the input lacks are
written as 0 and reported on stderr.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected IN and OUT (see --help)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--format is livelinkface or plain, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown track --input-format &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is a %2 track, not blend shapes: only blend-shape tracks can be converted</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::infer</name>
    <message>
        <source>--openface %1 is neither a file nor a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out %1: cannot create the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A .pth checkpoint of the paper&apos;s code, a .aubsmodel manifest, or &apos;baseline&apos; (the built-in FACS-to-ARKit mapping).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An OpenFace CSV, or a folder of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output CSV for one input; for a folder, the folder receiving _pred_&lt;key&gt;.csv files.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skip the model&apos;s moving average (the paper&apos;s models were trained with it).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>For a .pth: GRUNetPack, GRUNet, GRUNetNeg or FCNet (default: from the file name, then the keys).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicts ARKit blend shapes from OpenFace action units with the paper&apos;s GRU, another network of its code, or the FACS baseline, writing the paper&apos;s 52-column CSVs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>model: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 predictions (%2 frames) by %3; reading %4 s, inference %5 s, writing %6 s; %7 failed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::inspect</name>
    <message>
        <source>format</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>entries</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 fps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>resolution</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 Hz nominal, %2 Hz measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s (%2 to %3 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>invalid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 samples in %2 spans%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print a JSON array, one object per file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read every file as this format instead of detecting it (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nominal rate in Hz for files without one (default: the format&apos;s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no FILE given (see --help)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown track --format &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>meshes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2 vertices, %3 triangles, %4 morph targets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 vertices, %3 morph targets (%4 ARKit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 x %2 x %3 (model units); face %4 x %5 x %6%7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>: a figure, framed on its face</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ARKit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of 52 shapes driven</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mapped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 target names%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>; renamed: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unmapped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>audio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stream %1: %2%3, %4 Hz, %5 channels, %6 s, starts at %7 s (%8 ms after the video)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (no decoder)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Track, video, timecode-table or avatar (glTF) files.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reports what each file is and holds: detected format, channels, samples, rate (Hz), duration (s),
invalid samples and their spans (first-last sample index), and what the reader inferred.
Videos: frames, fps, duration and resolution. Avatars (.glb, .gltf): meshes, vertices, morph
targets, the ARKit shape each drives and which of the 52 none does. Exit 2 when any file cannot be read.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::lag</name>
    <message>
        <source>--channels expects AU:blendShape pairs separated by commas (e.g. AU26_r:jawOpen,AU45_r:eyeBlinkLeft), got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--channels names no pair</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown --method &apos;%1&apos; (one of: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>method      %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max_lag     %1 samples at %2 Hz%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (refined %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>delay_s     %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>offset_s    %1  (ARKit track offset on the recording clock)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max_corr    %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>confidence  peak NCC %1, peak ratio %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>openface    %1 frames, %2 fps  %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>arkit       %1 frames, %2 fps  %3%4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  (outlier: frame counts differ by more than 60)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--openface-dir and --arkit-dir need --out FILE for the lag table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unpaired OpenFace file (no ARKit file with its key): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unpaired ARKit file (no OpenFace file with its key): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>duplicate key, file ignored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 .csv files match neither key pattern (first: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no OpenFace/ARKit pair found (shard %1/%2 of %3 pairs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 pairs measured, %2 outliers, %3 failed, %4 unpaired; table: %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenFace CSV (the reference track).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ARKit blend-shape file: Live Link Face or plain CSV (the track to shift).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batch: folder of OpenFace CSVs, searched recursively.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batch: folder of ARKit CSVs, searched recursively.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batch: the lag table to write (the paper&apos;s columns plus outlier).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper (default), ncc or ncc-time; see docs/align.md.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channel pairs scored together, AU:blendShape[,...] (default AU26_r:jawOpen).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search only lags up to this many seconds either way.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shortest overlap a lag may leave, fraction of the shorter track.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ncc-time: the common time base (default: the higher frame rate).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refine the peak to a fraction of a frame (parabola; on in ncc, ncc-time).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Regular expression with named groups participant, volume, script (or key) pairing the files (default: the paper&apos;s naming).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The ARKit side&apos;s pattern when it differs from --key-pattern.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also write the paper&apos;s corrected pairs (ground_truth/ and au/ CSVs; outliers skipped).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Batch: add offset_s, peak_ncc and peak_ratio columns.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Single pair: print a JSON object.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measures the lag between an OpenFace AU track and an ARKit track by cross-correlation (AU26_r/5 against jawOpen by default), as the paper does (--method paper) or with the better methods beside it. One pair: --openface and --arkit. A data set: --openface-dir, --arkit-dir and --out, pairing files by key.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give either --openface and --arkit, or --openface-dir, --arkit-dir and --out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--openface and --arkit go together</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--openface-dir and --arkit-dir go together</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out writes the batch lag table; one pair prints its lag (--json for JSON)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::live</name>
    <message>
        <source>%1 expects a port number from 0 to 65535, got &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 expects an IPv4 or IPv6 address, got &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--to expects HOST:PORT, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Raw capture (datagrams back to back, as nc -ul writes them).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Receiver to send to (default 127.0.0.1:11111).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sends a raw Live Link Face capture to a receiver (the studio, aubs live record, Unreal)
at its original pace: each packet at its phone frame time, in the file&apos;s order.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected one CAPTURE (see --help)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--to needs a port other than 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs live send: %1 packets of %2 subject(s), %3 s, to %4 port %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>packets sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs live send: %1 packets sent; the latest left %2 ms after its time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>subject %1 (%2) from %3: %4 packets (%5 header-only), %6 frames, %7 lost, %8 repeated, %9 out of order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>datagrams: %1 received, %2 refused%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>last refused: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>take written: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Address to listen on (default: every IPv4 and IPv6 address).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UDP port to listen on (default 11111, Live Link Face&apos;s; 0: any free port).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seconds to record (at most 86400).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Take folder to create (one folder per phone inside).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slate name of the take (default aubs).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also record this camera (a V4L2 device such as /dev/video0, or a video file as a stand-in).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Receives Live Link Face&apos;s stream for a while and writes what arrives as a take folder in
the app&apos;s layout (CSV, frame_log.csv with the host clock, take.json) per phone.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected --duration and --out (see --help)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--duration is at most %1 s, got %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs live record: subject %1 from %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs live record: listening on %1 port %2 for %3 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs live record: subject %1 has sent nothing for %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera: %1 frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no Live Link Face sample arrived in %1 s: nothing recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no Live Link Face sample arrived in %1 s: only the camera&apos;s video was recorded (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>project: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs live send CAPTURE --to HOST:PORT      replay a raw capture at its pace
aubs live record --port P --duration S --out DIR   record a take from the stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected &apos;send&apos; or &apos;record&apos; (see aubs live --help), got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::render</name>
    <message>
        <source>not built in: this aubs was built without VTK (AUBS_BUILD_GUI=OFF); use a build with the studio to render avatars</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::split</name>
    <message>
        <source>A text file of recording keys, one per line (any order), or a data set&apos;s folder (its recordings keyed &lt;participant&gt;!&lt;volume&gt;!&lt;script&gt; from the file names, as the dataset panel keys them).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed of torch.Generator().manual_seed (default 42, the paper&apos;s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Train, validation and test fractions (default the paper&apos;s 0.7,0.1,0.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording (the paper&apos;s split of the sorted keys) or participant (the sorted participants are split, each with all its recordings: no speaker in two parts).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print {&quot;train&quot;: [...], &quot;validation&quot;: [...], &quot;test&quot;: [...]}.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Splits recording keys into train, validation and test parts as the paper&apos;s code did:
the keys sorted, then PyTorch&apos;s random_split(keys, [0.7, 0.1, 0.2],
generator=torch.Generator().manual_seed(42)), reproduced exactly (3,750 keys give
2,625 / 375 / 750). Without --json prints one line per key: part, tab, key.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--keys FILE_OR_DIR is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--seed expects a non-negative integer, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--by is recording or participant, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs split: ignored (no recording key in its name): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs split: %1 train, %2 validation, %3 test</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::cli::train</name>
    <message>
        <source>Corrected pairs as `aubs lag --export-aligned DIR` writes them (DIR/au, DIR/ground_truth).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenFace CSVs (the paper&apos;s names), paired with --arkit-dir, lag-corrected on the way.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ARKit captures (the paper&apos;s names).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper (random_split of the sorted keys, PyTorch&apos;s exactly), participant (no speaker in two parts) or a JSON file {&quot;train&quot;: [...], &quot;validation&quot;: [...], &quot;test&quot;: [...]} (aubs split --json).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed of the split (default 42, the paper&apos;s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Train, validation and test fractions (default 0.7,0.1,0.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GRU hidden size (default 256).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sequences per batch (default 8).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rmse (sqrt(MSE + 1e-7), the default), mse or l1, per sequence, summed over the batch.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adam&apos;s learning rate (default 1e-3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Adam&apos;s L2 weight decay (default 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none, step (StepLR), multistep (MultiStepLR) or cosine (CosineAnnealingLR).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>StepLR&apos;s step_size in epochs (default 30).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MultiStepLR&apos;s milestones (default 30,60,90).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>StepLR / MultiStepLR factor (default 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CosineAnnealingLR&apos;s T_max in epochs (default 100).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Epochs without a lower validation loss before stopping (default 10).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At most this many epochs (default 100).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dropout of the linear layer&apos;s outputs while training (default 0.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start from this GRUNetPack checkpoint instead of N(0, 0.01).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper (a new random batch order every epoch) or none (the split&apos;s order).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed of the initial weights, batch order and dropout (default 42).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training threads (default 1; the same seed and threads give the same weights).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>best (the weights of the lowest validation loss, the default) or last (the paper&apos;s notebook).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model&apos;s name in the manifest and the studio.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continue the interrupted run whose state is in DIR (NAME.training beside its --out).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run every configuration of this JSON file (an object of option overrides per entry of &quot;configs&quot;); --out is then a folder and each configuration writes &lt;name&gt;.pth there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model to write: MODEL.pth, with MODEL.aubsmodel, MODEL.test-metrics.json and MODEL.test-predictions/ beside it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print each configuration&apos;s outcome as JSON at the end.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 expects a whole number of at least %2, got &apos;%3&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 expects a number in [%2, %3), got &apos;%4&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 expects a non-negative integer, got &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--%1 is one of %2, got &apos;%3&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>give either --pairs DIR or both --openface-dir and --arkit-dir</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--milestones expects epochs separated by commas, got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reading the data</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1data: %2 train (%3 frames), %4 validation, %5 test recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1epoch %2/%3  train %4  validation %5  lr %6  %7 s%8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  best</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs train: cancelled; the last finished epoch is kept in %1: continue with --resume %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1test (%2 recordings, epoch %3 kept: %4): RMSE %5  R2 %6  precision %7  recall %8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1wrote %2, %3, %4, %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected {&quot;configs&quot;: [{&quot;name&quot;: ..., option: value, ...}, ...]} with at least one configuration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>configs[%1] needs a &quot;name&quot; of its own, usable as a file name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>configs[%1].%2 must be a number or a string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trains the paper&apos;s GRUNetPack (GRU 17 -&gt; H, Linear -&gt; 52, Dropout, ReLU) with Adam, early stopping on the
validation loss, PyTorch&apos;s losses and schedulers, on the paper&apos;s split; prints one line per epoch
and the test metrics (core/metrics) of the kept weights. The training state is saved after every
epoch in MODEL.training/; Ctrl+C stops, --resume MODEL.training continues to the same weights.
Example: aubs train --pairs aligned/ --out GRUNetPack_RMSELoss_whole.pth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>--out MODEL.pth (or, with --sweep, a folder) is required</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs train: --resume continues with the run&apos;s saved options; ignored: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the output folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>configuration %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::infer::BatchPrediction</name>
    <message>
        <source>lacks some of the model&apos;s inputs (%1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::infer::Model</name>
    <message>
        <source>the state_dict has no %1 (its keys: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has shape %2, expected %3 dimensions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: only one unidirectional GRU layer (the paper&apos;s models) is supported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 weights do not fit together: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the model has %1 outputs; a checkpoint names none, so only the paper&apos;s 52 (or 61 with rotations) are understood: describe other outputs in a .aubsmodel manifest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>manifest: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 must be an array of names</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 must hold only strings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>input channel %1 is not an action unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>output channel %1 is not an ARKit blend shape or rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map entry %1 is not among the outputs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map entry %1 has no &quot;weights&quot; object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map entry %1 uses %2, which is not an input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>map entry %1: the weight of %2 is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2) from %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>architecture %1 is not one of GRUNetPack, GRUNet, GRUNetNeg, FCNet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, GRU hidden size %2, read from a PyTorch state_dict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, read from a PyTorch state_dict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the model takes %1 inputs; a checkpoint names none, so only the paper&apos;s 17 OpenFace intensities are understood: describe other inputs in a .aubsmodel manifest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON error at byte %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;format&quot; must be &quot;aubsmodel&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only &quot;version&quot;: 1 is understood</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;architecture&quot; %1 is not one of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>input.preprocessing %1 is not &quot;moving_average&quot; or &quot;none&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>input.window must be at least 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>output.clamp supports only [0, 1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;weights&quot; must name the .pth checkpoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>output.clamp is only for LinearMap models (the paper&apos;s networks are not clamped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>input.channels names %1 channels, the network takes %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>output.channels names %1 channels, the network gives %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a manifest of %1 bytes is too large</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::infer::Prediction</name>
    <message>
        <source>(AU track)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw intensities</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1-frame trailing moving average with mean fill</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicted by %1 from %2; input: %3 AU intensities x %4, %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the model needs channel %1, which the track lacks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is missing at frame %2 (time %3 s): the model needs every value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 frames are fewer than the %2-frame moving average needs (use raw input)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::infer::StateDictPickle</name>
    <message>
        <source>%1, byte %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the pickle ends inside an opcode&apos;s argument</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a GLOBAL name is not terminated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the pickle&apos;s stack grows beyond %1 values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stack underflow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no MARK before this opcode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SETITEM(S) on a %1, not a dict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SETITEMS with an odd number of values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>APPEND(S) on a %1, not a list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forbidden global %1: a state_dict needs only OrderedDict, tensor rebuilding and storage types; the checkpoint is not loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1 is a %2, expected a tuple of ints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1 holds a %2, expected ints</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>persistent id is not (&apos;storage&apos;, torch.&lt;Type&gt;Storage, key, location, numel)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>storage %1 has a negative size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>REDUCE on a %1: only allow-listed globals can be called</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>REDUCE arguments are a %1, not a tuple</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OrderedDict called with arguments</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>_rebuild_tensor_v2 arguments are not (storage, offset, size, stride, requires_grad, hooks)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor size and stride have different lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>_rebuild_parameter arguments are not (tensor, requires_grad, hooks)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cannot be called</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pickle protocol %1 is not supported (2 to 5 are)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an integer of %1 bytes is too large</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>memo entry %1 was never stored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STACK_GLOBAL needs two strings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BUILD of a %1 with a %2 state: only a dict&apos;s metadata may be set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pickle opcode 0x%1%2 is not allowed in a state_dict</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the pickle has no STOP opcode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 holds a %2, not a state_dict (a dict of tensors)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a state_dict key is a %2, not a string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 is a %3, not a tensor</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::infer::TorchCheckpoint</name>
    <message>
        <source>zip archive without &lt;archive&gt;/data.pkl: not a PyTorch checkpoint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1 has dtype %2; float32 or float64 expected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1: storage entry %2 is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1: storage of %2 elements exceeds the 1 GiB limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1: storage entry %2 has %3 bytes, the pickle says %4 elements (%5 bytes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1 has a negative dimension %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1 of shape %2 is too large</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1 of shape %2 has strides %3: only contiguous tensors are read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1 of shape %2 at offset %3 reaches outside its storage of %4 elements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 says %2; only little-endian checkpoints are read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>tensor %1: storage %2 is described with two different sizes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::infer::ZipArchive</name>
    <message>
        <source>file not found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a zip archive (PyTorch checkpoints written by torch.save since PyTorch 1.6 are zip files; the older format is not read)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unreadable zip directory entry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zip entry %1 is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zip entry %1 declares %2 bytes, more than the %3 allowed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zip entry %1 cannot be opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zip entry %1 is truncated or larger than its declared %2 bytes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>zip entry %1 fails its CRC check</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::live</name>
    <message>
        <source>datagram ends at byte %1 inside the length of the %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 length %2 at byte %3 is past the end of the datagram (%4 bytes left)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 at byte %2 is not UTF-8</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty datagram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>packet version %1, expected %2 (Live Link Face in ARKit mode; MetaHuman Animator streams and other versions are not read)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>datagram ends at byte %1 inside the frame time (%2 bytes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame rate %1/%2 is not a positive rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>blend-shape count %1 at byte %2, expected %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>datagram of %1 bytes ends inside the %2 values (needs %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>value %1 (%2) is not a finite number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bytes after the values (a packet ends at byte %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty capture: no packet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>byte %1: not a Live Link Face packet (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no packet ends where the next could start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 packets, all header-only: no sample in the capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>raw Live Link Face capture: %1 packets (%2 header-only) from %3 subject(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>subject %1 read; times from the phone&apos;s frame times at %2 fps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>subject %1 not read (one track per file: the first subject with values)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frames: %1 lost, %2 repeated (dropped), %3 out of order (put in place), %4 restarts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no host clock time in its first line</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a take without any phone&apos;s rows has no project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no take.json: not a take folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a JSON object: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a partial last line of %2 bytes cut</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot cut the partial last line: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the take folder exists and is not empty: a take is never written over another</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the take folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no &apos;csv&apos; naming the take&apos;s CSV: not a take recorded by aubs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame_log.csv: %1 line(s) without their row dropped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 lines for %2 rows: the frame log was not written by aubs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>take recovered: %1 rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not recovered: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open the video file standing in for a camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open the camera (V4L2): no such device, or it is in use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera reports a frame size of %1 x %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write a Motion-JPEG AVI here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera stand-in %1 ended after %2 frames: video stopped, the take goes on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the camera %1 stopped delivering frames after %2: video stopped, the take goes on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot write: %2; video stopped, the take goes on</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::live::CaptureSender</name>
    <message>
        <source>cannot send packet %1 to %2 port %3: %4</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::live::Receiver</name>
    <message>
        <source>cannot listen on %1 port %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>datagram of %1 bytes from %2 dropped: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>subject &apos;%1&apos; from %2 ignored: already %3 subjects</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::live::TakeRecorder</name>
    <message>
        <source>the take folder exists and is not empty: a take is never written over another</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the take folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording of subject %1 stopped, the rows so far are kept: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::metrics</name>
    <message>
        <source>not an `aubs metrics --json` output (expected &quot;tool&quot;: &quot;aubs metrics&quot; and a &quot;recordings&quot; array)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recordings[%1] has no &quot;key&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty file; expected the CSV header of `aubs metrics --out FILE.csv`</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missing column &apos;%1&apos; (expected the header of `aubs metrics --out FILE.csv`)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 fields, expected %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a whole number (column %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number (column %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean (%1 recordings)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>invalid JSON at byte %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>was computed with other settings than %1; shards must share every option</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording %1 (%2) is also in another input; were the same shard&apos;s outputs given twice?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no such file or folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not an `aubs compare-video --out FILE.json` output (expected &quot;tool&quot;: &quot;aubs compare-video&quot; and &quot;frames&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1 is %2x%3 but %4&apos;s is %5x%6; render both at one size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>label (recordings)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::report</name>
    <message>
        <source>Summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prediction set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Average</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame-weighted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per recording, over the flattened frames × 52 values: RMSE = sqrt(mean((p − t)²) + 1e-7) (the paper&apos;s RMSELoss), MAE = mean |p − t|, R² = 1 − Σ(t − p)² / Σ(t − mean t)² (torchmetrics R2Score on the flat vector, one pooled value), cosine similarity of the flat vectors; activation precision = #(p and t active) / #(p active), recall = #(p and t active) / #(t active), %1. Frames compared in %2 mode: %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>active meaning above %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>active meaning not exactly zero, as the paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>by index, truncated to the shorter stream, as the paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predictions interpolated linearly at ground-truth timestamps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per blend shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE per blend shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE (lower is better)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean over recordings of each shape&apos;s RMSE (its frames only).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R² per blend shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R² (higher is better; clipped at −1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shapes the ground truth never moves have no R² (no bar).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Activation recall per blend shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share of the ground truth&apos;s active frames the prediction also activates.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Blend shape</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Region</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MAE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pearson r</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Precision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Means over recordings of the per-shape scores; – where undefined (a shape that never moves or never activates).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no compared recording has this key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: RMSE %2, R² %3, precision %4, recall %5 over %6 frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording with the median RMSE of %1 (a typical take)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording asked for</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s, ground-truth clock)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shapes shown: %1 (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the four the ground truth moves most</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as asked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Absolute error |prediction − ground truth| of %1, every blend shape over time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>|error|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>By %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lag between OpenFace and ARKit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Median</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max_lag (frames)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>delay (s; the paper&apos;s delay_ms column)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>max_corr</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 recordings from %2: lag of AU26_r against JawOpen by cross-correlation (au_bs_lagMeasure). Negative max_lag: the ARKit stream starts later.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recordings per lag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Video comparison</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 against %2: %3 frames compared (%4 and %5 in the files), %6x%7. Mean SSIM %8 (grayscale, %9 window); mean PSNR %10 dB over %11 differing frames, %12 frames identical. PSNR uses peak 255 in double precision over the colour frames; the paper&apos;s notebook subtracted uint8 arrays, which wraps squared differences modulo 256 (its value is kept per frame in video.csv as psnr_paper_uint8).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the notebook&apos;s 7×7 uniform</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>11×11 Gaussian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SSIM per frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PSNR per frame (identical frames omitted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame %1, the lowest SSIM (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left: %1; middle: %2; right: the SSIM map (dark = different) with regions over 40 px boxed, as the notebook draws them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Problem</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ground truth without prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 prediction without ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>name does not match the key pattern</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key found twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>could not be read or compared</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Files left out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Provenance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Created %1 by aubs %2. Command: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Settings: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Role</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bytes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 input files.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 recordings, prediction sets %2, %3 mode · aubs %4 · %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lag table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No recording could be compared: see the files left out below.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot be read for its hash: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>read error while hashing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Per annotation label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE per label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean over the recordings that have the label of the RMSE over that label&apos;s frames.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each label&apos;s frames scored on their own (pooled over its intervals within a recording), then averaged over recordings as the paper does.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Coding agreement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>AU / label</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kappa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>precision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>events (reference / other)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>matched</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean |onset| s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean |offset| s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 against %2 over %3 frames%4 (%5). Cohen&apos;s kappa frame by frame; precision and recall take the first as the reference; events matched one to one by overlap.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, %1 OpenFace frames without tracking left out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>agreement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>paper mean</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1% interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper mean: the mean over recordings, each counting once, as the paper reports it; interval: %1% bootstrap interval of that mean over recordings (%2 resamples, seed %3). Frame-weighted: each recording weighs by its frames.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rows in Live Link Face order (eyes, jaw, mouth, brows, cheeks, nose, tongue); colour scale to the largest error.%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Each column is the largest error of its %1 frames.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::studio::Demo</name>
    <message>
        <source>&lt;p&gt;&lt;b&gt;This demo combines recordings that are not of the same take.&lt;/b&gt; No public recording has both a face video and an ARKit capture of the same performance, so the tracks do not correspond frame by frame: the demo shows how the studio works, not how well a model performs.&lt;/p&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Ground truth&lt;/b&gt;: a real iPhone ARKit capture made with Epic&apos;s Live Link Face (S07-001.csv, from alexdjulin/LiveLinkFace-CSV-Retarget-For-Motionbuilder, MIT licence, © 2021 Alexandre Donciu-Julin).&lt;/li&gt;&lt;li&gt;&lt;b&gt;Video&lt;/b&gt;: a face video by Wolfgang Langer on Pexels (Pexels licence), as shipped in the py-feat test data (cosanlab/py-feat, MIT licence).&lt;/li&gt;&lt;li&gt;&lt;b&gt;AU input&lt;/b&gt;: a real OpenFace 2.0 output (OpenFace_Test.csv, py-feat test data, MIT licence, © 2022 py-feat authors), from yet another video.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Prediction&lt;/b&gt;: this project&apos;s FACS-to-ARKit baseline model run on that OpenFace output (aubs infer --model baseline).&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Details: resources/demo/NOTICE.md.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::studio::ExportReportDialog</name>
    <message>
        <source>The current recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The data set of the dataset panel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also write the PDF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a data set in the dataset panel first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paper: frames by index</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time: predictions interpolated at ground-truth times</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shapes whose curves the report plots; none checked: the four the ground truth moves most.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Output (HTML):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Title:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Report on:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mode:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shapes to plot:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose where to write the report.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(File &gt; Export report)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computing the metrics and writing the report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled: nothing was written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The report could not be written: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) could not be read (listed in the report).</source>
        <translation>
            <numerusform>%n file could not be read (listed in the report).</numerusform>
            <numerusform>%n files could not be read (listed in the report).</numerusform>
        </translation>
    </message>
    <message>
        <source>HTML report (*.html)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only outside the annotations the metrics panel leaves out (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only inside the annotations the metrics panel scores (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(File &gt; Export report, scored outside %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(File &gt; Export report, scored inside %1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::studio::MainWindow</name>
    <message>
        <source>Projects and recordings (*.aubs *.csv *.npy *.json *.mp4 *.mkv *.avi *.wmv *.mov);;aubs projects (*.aubs);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Add files to the recording…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save project &amp;as…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Close recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play / pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back one second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forward one second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go to end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Faster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slower</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normal speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow the system</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The new language applies when the studio starts again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the &amp;demo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About this &amp;demo…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About this demo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About aubs-studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About aubs-studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;aubs-studio %1&lt;/b&gt;&lt;/p&gt;&lt;p&gt;A studio for research on facial action units and ARKit blend shapes.&lt;/p&gt;&lt;p&gt;GPL-3.0-or-later.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] — aubs-studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s):</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open one project at a time (got %1 projects and %2 other files).</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Add %n file(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Some files could not be opened</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Missing files</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) of this project could not be read. The tracks are kept (marked &quot;missing&quot; in the timeline) and saving keeps them; locate the files now or later with a right-click on the track.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Locate files…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Later</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Locate %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot use this file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>aubs projects (*.aubs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No demo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The demo (resources/demo/demo.aubs) was not found; set AUBS_DEMO_DIR to its folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an unsaved recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The studio did not close normally. Recover the unsaved changes to %1 (%n track(s), saved %2)?</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Recovered changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the changes to this recording first?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export report…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::studio::Panels</name>
    <message>
        <source>Video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Channels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Curves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Metrics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dataset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Annotations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Avatar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Training</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::train::JsonFile</name>
    <message>
        <source>JSON error at byte %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 bytes: more than the %2 a file of this kind may have</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::train::ModelTraining</name>
    <message>
        <source>cannot create the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open the training state: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a training state of %1 bytes is too large</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the folder for the training state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GRUNetPack H=%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GRUNetPack (GRU 17 -&gt; %1, Linear -&gt; 52, ReLU) trained by aubs %2 on %3 recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>: the checkpoint has no such tensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 must have shape (%2) for a GRUNetPack of hidden size %3 (17 inputs, 52 outputs)%4</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::train::Split</name>
    <message>
        <source>%1 items: at most %2 can be split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no fractions given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the fractions sum to %1; they must sum to 1 (and not exceed it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fraction %1 (%2) is not between 0 and 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected three numbers separated by commas (e.g. 0.7,0.1,0.2), got &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>three fractions are needed (train, validation, test), got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>randperm of %1 items: at most %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key %1 is given twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key %1 names no participant (expected &lt;participant&gt;!&lt;volume&gt;!&lt;script&gt;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the %1 part is empty (%2 %3 split %4 / %5 / %6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>participants</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected an object {&quot;train&quot;: [keys], &quot;validation&quot;: [keys], &quot;test&quot;: [keys]}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be an array of recording keys</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot;[%2] is not a recording key (a non-empty string)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key %1 is given twice in &quot;%2&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key %1 is in both &quot;%2&quot; and &quot;%3&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&quot;%1&quot; is empty: training needs recordings in every part</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no such file or folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>more than %1 recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a key list of %1 bytes is too large</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key %1 is given twice (first on line %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no recording in this folder has a key &lt;participant&gt;!&lt;volume&gt;!&lt;script&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no key in this file (expected one per line)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::train::SweepTable</name>
    <message>
        <source>no &quot;training&quot; record with test metrics: not a model aubs train wrote</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>configuration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>network</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>scheduler</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>batch size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hidden size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>patience</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>RMSE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>activation precision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recall</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>aubs::train::TrainingData</name>
    <message>
        <source>%1 frames, its input %2 has %3: the two files of a corrected pair have the same number of frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 frames, fewer than the %2-frame moving average of the paper&apos;s preprocessing needs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not a folder of corrected pairs: expected au/ and ground_truth/ in it (as `aubs lag --export-aligned DIR` writes them)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no ground_truth/%1.csv for this input: a recording is missing its ground truth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no au/%1.csv for this ground truth: a recording is missing its input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no corrected pair in au/ and ground_truth/</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>more than %1 recordings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left out, no ARKit capture with its key: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left out, no OpenFace file with its key: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left out, a second file for a key already taken: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no OpenFace file pairs with an ARKit capture of %1 by key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left out as the paper&apos;s outlier (%1 OpenFace frames, %2 ARKit frames): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 invalid frames used as read (as the paper did): %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>every pair is an outlier: nothing to train on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key %1 is in two parts of the split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>names %1 recordings the data lacks (%2): %3%4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>column %1 appears twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no value at frame %2: training needs every value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the ground truth lacks %1 of the 52 blend shapes: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>column %1 is not one of the 17 AU intensities the model takes (the input of a corrected pair holds AU01_r ... AU45_r only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>channels beyond the 52 blend shapes (%1): every pair must have the same channels, as the export writes them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the input lacks %1 of the 17 AU intensities: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 fields, the header has %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is %2, not a number: training needs every value (the export writes none missing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>empty</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
