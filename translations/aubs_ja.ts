<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja">
<context>
    <name>AudioDecoder</name>
    <message>
        <source>audio stream %1: cannot set up its decoder</source>
        <translation>音声ストリーム %1: デコーダーを準備できません</translation>
    </message>
    <message>
        <source>audio stream %1: cannot open the %2 decoder (%3)</source>
        <translation>音声ストリーム %1: %2 デコーダーを開けません（%3）</translation>
    </message>
    <message>
        <source>has no audio stream</source>
        <translation>音声ストリームがありません</translation>
    </message>
    <message>
        <source>has no audio stream %1</source>
        <translation>音声ストリーム %1 がありません</translation>
    </message>
    <message>
        <source>audio stream %1: this build of FFmpeg has no decoder for %2</source>
        <translation>音声ストリーム %1: この FFmpeg のビルドには %2 のデコーダーがありません</translation>
    </message>
    <message>
        <source>audio stream %1: sample rate %2 Hz; expected 1 to %3 Hz</source>
        <translation>音声ストリーム %1: サンプルレート %2 Hz。1〜%3 Hz が必要です</translation>
    </message>
    <message>
        <source>audio stream %1: %2 channels; expected 1 to %3</source>
        <translation>音声ストリーム %1: %2 チャンネル。1〜%3 チャンネルが必要です</translation>
    </message>
    <message>
        <source>audio stream %1: the channel count changes from %2 to %3 mid-stream</source>
        <translation>音声ストリーム %1: 途中でチャンネル数が %2 から %3 に変わります</translation>
    </message>
    <message>
        <source>audio stream %1: the sample rate changes from %2 to %3 Hz mid-stream</source>
        <translation>音声ストリーム %1: 途中でサンプルレートが %2 から %3 Hz に変わります</translation>
    </message>
    <message>
        <source>audio stream %1: cannot convert its samples to float</source>
        <translation>音声ストリーム %1: サンプルを浮動小数点に変換できません</translation>
    </message>
    <message>
        <source>audio stream %1: sample conversion failed (%2)</source>
        <translation>音声ストリーム %1: サンプルの変換に失敗しました（%2）</translation>
    </message>
    <message>
        <source>no such file</source>
        <translation>ファイルがありません</translation>
    </message>
    <message>
        <source>not a media file FFmpeg can open (%1)</source>
        <translation>FFmpeg で開けるメディアファイルではありません（%1）</translation>
    </message>
    <message>
        <source>cannot read the stream headers (%1)</source>
        <translation>ストリームのヘッダーを読めません（%1）</translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation>書き込めません: %1</translation>
    </message>
    <message>
        <source>more than 4 GiB of samples: a WAV file cannot hold them; write a part of the stream instead</source>
        <translation>サンプルが 4 GiB を超えます: WAV ファイルには収まりません。ストリームの一部だけを書き出してください</translation>
    </message>
</context>
<context>
    <name>aubs</name>
    <message>
        <source>&apos;%1&apos; (column %2) and &apos;%3&apos; (column %4) are the same blend shape %5</source>
        <translation>&apos;%1&apos;（%2 列目）と &apos;%3&apos;（%4 列目）は同じブレンドシェイプ %5 です</translation>
    </message>
    <message>
        <source>no ARKit blend-shape name among %1 names (first: &apos;%2&apos;)</source>
        <translation>%1 個の名前に ARKit のブレンドシェイプ名がありません（最初: &apos;%2&apos;）</translation>
    </message>
    <message>
        <source>%1 blend shapes and %2 rotations mapped to canonical names</source>
        <translation>%1 個のブレンドシェイプと %2 個の回転を標準名に対応付けました</translation>
    </message>
    <message>
        <source>unmapped names left out: %1</source>
        <translation>対応のない名前は除外しました: %1</translation>
    </message>
    <message>
        <source>ignored: %1</source>
        <translation>無視: %1</translation>
    </message>
    <message>
        <source>blend shapes absent from the file: %1</source>
        <translation>ファイルにないブレンドシェイプ: %1</translation>
    </message>
    <message>
        <source>column &apos;%1&apos; appears twice (columns %2 and %3)</source>
        <translation>列 &apos;%1&apos; が 2 回現れます（%2 列目と %3 列目）</translation>
    </message>
    <message>
        <source>time %1 s is earlier than the previous row&apos;s %2 s</source>
        <translation>時刻 %1 秒が前の行の %2 秒より前です</translation>
    </message>
    <message>
        <source>no data rows after the header</source>
        <translation>ヘッダーの後にデータ行がありません</translation>
    </message>
    <message>
        <source>, leading index column skipped</source>
        <translation>、先頭のインデックス列は読み飛ばしました</translation>
    </message>
    <message>
        <source>%1 rows with empty or nan cells marked invalid (NaN)</source>
        <translation>空または nan のセルを含む %1 行を無効（NaN）にしました</translation>
    </message>
    <message>
        <source>timestamps from column &apos;%1&apos;; measured rate %2 Hz</source>
        <translation>時刻は列 &apos;%1&apos; から。実測レート %2 Hz</translation>
    </message>
    <message>
        <source>no time column: %1 Hz given by the caller</source>
        <translation>時刻列なし: 呼び出し側が指定した %1 Hz</translation>
    </message>
    <message>
        <source>no time column: %1 Hz assumed (%2; override with the rate option)</source>
        <translation>時刻列なし: %1 Hz と仮定（%2。レートのオプションで変更できます）</translation>
    </message>
    <message>
        <source>plain blend-shape CSV</source>
        <translation>プレーンなブレンドシェイプ CSV</translation>
    </message>
    <message>
        <source>the paper&apos;s nominal ARKit rate</source>
        <translation>論文の公称 ARKit レート</translation>
    </message>
    <message>
        <source>MediaPipe blend-shape CSV</source>
        <translation>MediaPipe のブレンドシェイプ CSV</translation>
    </message>
    <message>
        <source>a webcam&apos;s usual rate</source>
        <translation>Web カメラの一般的なレート</translation>
    </message>
    <message>
        <source>the track has no ARKit blend-shape channel to write</source>
        <translation>トラックに書き出せる ARKit ブレンドシェイプのチャンネルがありません</translation>
    </message>
    <message>
        <source>blend shapes absent from the track written as 0: %1</source>
        <translation>トラックにないブレンドシェイプは 0 として書き出しました: %1</translation>
    </message>
    <message>
        <source>rotations absent from the track written as 0: %1</source>
        <translation>トラックにない回転は 0 として書き出しました: %1</translation>
    </message>
    <message>
        <source>the track has no rate: Live Link Face timecodes need one</source>
        <translation>トラックにレートがありません: Live Link Face のタイムコードにはレートが必要です</translation>
    </message>
    <message>
        <source>timecode rate %1 fps for a track at %2 Hz (timecodes count whole frames per second)</source>
        <translation>%2 Hz のトラックにタイムコードレート %1 fps（タイムコードは 1 秒あたりの整数フレームで数えます）</translation>
    </message>
    <message>
        <source>%1 NaN values in valid samples written as empty cells</source>
        <translation>有効なサンプル中の NaN 値 %1 個を空のセルとして書き出しました</translation>
    </message>
    <message>
        <source>%1 invalid samples written with their values (the paper&apos;s layout cannot mark them)</source>
        <translation>無効なサンプル %1 個を値のまま書き出しました（論文のレイアウトでは無効を示せません）</translation>
    </message>
    <message>
        <source>%1 NaN values written as empty cells</source>
        <translation>NaN 値 %1 個を空のセルとして書き出しました</translation>
    </message>
    <message>
        <source>holds NUL bytes: a binary file, not delimited text</source>
        <translation>NUL バイトを含みます: 区切りテキストではなくバイナリファイルです</translation>
    </message>
    <message>
        <source>empty file: expected a header row</source>
        <translation>空のファイルです: ヘッダー行が必要です</translation>
    </message>
    <message>
        <source>expected a finite number in column &apos;%1&apos;, found &apos;%2&apos;</source>
        <translation>列 &apos;%1&apos; に有限の数値が必要ですが、&apos;%2&apos; がありました</translation>
    </message>
    <message>
        <source>expected %1 fields as in the header, found more</source>
        <translation>ヘッダーと同じ %1 個のフィールドが必要ですが、それより多くあります</translation>
    </message>
    <message>
        <source>expected %1 fields as in the header, found %2: truncated row</source>
        <translation>ヘッダーと同じ %1 個のフィールドが必要ですが、%2 個でした: 行が途中で切れています</translation>
    </message>
    <message>
        <source>expected a number in column &apos;%1&apos;, found &apos;%2&apos;</source>
        <translation>列 &apos;%1&apos; に数値が必要ですが、&apos;%2&apos; がありました</translation>
    </message>
    <message>
        <source>not a NumPy .npy file (no \x93NUMPY magic)</source>
        <translation>NumPy の .npy ファイルではありません（\x93NUMPY のマジックがありません）</translation>
    </message>
    <message>
        <source>truncated .npy header</source>
        <translation>.npy ヘッダーが途中で切れています</translation>
    </message>
    <message>
        <source>.npy format version %1 is not supported (1 to 3 are)</source>
        <translation>.npy 形式のバージョン %1 には対応していません（対応は 1～3）</translation>
    </message>
    <message>
        <source>truncated .npy header: %1 bytes announced, %2 present</source>
        <translation>.npy ヘッダーが途中で切れています: %1 バイトと宣言され、%2 バイトしかありません</translation>
    </message>
    <message>
        <source>.npy header lacks descr, fortran_order or shape: %1</source>
        <translation>.npy ヘッダーに descr、fortran_order、shape のいずれかがありません: %1</translation>
    </message>
    <message>
        <source>.npy shape &apos;(%1)&apos; is not a tuple of sizes</source>
        <translation>.npy の shape &apos;(%1)&apos; がサイズのタプルではありません</translation>
    </message>
    <message>
        <source>expected an array of N x 52 blend shapes, found shape (%1)</source>
        <translation>N x 52 のブレンドシェイプ配列が必要ですが、shape (%1) でした</translation>
    </message>
    <message>
        <source>expected float32 or float64 values (&apos;&lt;f4&apos;, &apos;&lt;f8&apos;), found dtype &apos;%1&apos;</source>
        <translation>float32 か float64 の値（&apos;&lt;f4&apos;、&apos;&lt;f8&apos;）が必要ですが、dtype &apos;%1&apos; でした</translation>
    </message>
    <message>
        <source>unknown byte order in dtype &apos;%1&apos;</source>
        <translation>dtype &apos;%1&apos; のバイト順が不明です</translation>
    </message>
    <message>
        <source>truncated: shape (%1, %2) of %3 needs %4 bytes of data, the file has %5</source>
        <translation>途中で切れています: %3 の shape (%1, %2) には %4 バイトのデータが必要ですが、ファイルは %5 バイトです</translation>
    </message>
    <message>
        <source>EmoTalk .npy, %1 x %2 %3%4, alphabetical ARKit order reordered to canonical</source>
        <translation>EmoTalk .npy、%1 x %2 %3%4、アルファベット順の ARKit を標準の順に並べ替えました</translation>
    </message>
    <message>
        <source> (Fortran order)</source>
        <translation>（Fortran 順）</translation>
    </message>
    <message>
        <source>rate %1 Hz given by the caller</source>
        <translation>呼び出し側が指定したレート %1 Hz</translation>
    </message>
    <message>
        <source>rate %1 Hz (EmoTalk&apos;s output rate; the file has no time)</source>
        <translation>レート %1 Hz（EmoTalk の出力レート。ファイルに時刻はありません）</translation>
    </message>
    <message>
        <source>%1 samples with NaN or infinite values marked invalid (NaN)</source>
        <translation>NaN または無限大の値を含む %1 サンプルを無効（NaN）にしました</translation>
    </message>
    <message>
        <source>file of %1 bytes is larger than the %2 bytes this format may have</source>
        <translation>%1 バイトのファイルは、この形式の上限 %2 バイトを超えています</translation>
    </message>
    <message>
        <source>file of %1 bytes does not fit in the %2 bytes of memory available</source>
        <translation>%1 バイトのファイルは、使用可能なメモリ %2 バイトに収まりません</translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation>開けません: %1</translation>
    </message>
    <message>
        <source>read error: %1</source>
        <translation>読み込みエラー: %1</translation>
    </message>
    <message>
        <source>%1 rows x %2 columns need %3 MB, more than the %4 MB of memory available</source>
        <translation>%1 行 x %2 列には %3 MB が必要で、使用可能なメモリ %4 MB を超えます</translation>
    </message>
    <message>
        <source>a video, not a track (probe it with probeVideo)</source>
        <translation>トラックではなく動画です（probeVideo で調べてください）</translation>
    </message>
    <message>
        <source>a timecode table (Filename, Timecode), not a track</source>
        <translation>トラックではなくタイムコード表（Filename, Timecode）です</translation>
    </message>
    <message>
        <source>unknown format</source>
        <translation>不明な形式</translation>
    </message>
    <message>
        <source>invalid JSON: %1</source>
        <translation>JSON が不正です: %1</translation>
    </message>
    <message>
        <source>expected a list of frames (or {&quot;frames&quot;: [...]}) of MediaPipe blend-shape results</source>
        <translation>MediaPipe のブレンドシェイプ結果のフレームのリスト（または {&quot;frames&quot;: [...]}）が必要です</translation>
    </message>
    <message>
        <source>no frame holds blend-shape categories ({&quot;categoryName&quot;: ..., &quot;score&quot;: ...})</source>
        <translation>ブレンドシェイプのカテゴリ（{&quot;categoryName&quot;: ..., &quot;score&quot;: ...}）を持つフレームがありません</translation>
    </message>
    <message>
        <source>frame %1 is not a JSON object</source>
        <translation>フレーム %1 が JSON オブジェクトではありません</translation>
    </message>
    <message>
        <source>frame %1: timestamp %2 s is earlier than the previous frame&apos;s %3 s</source>
        <translation>フレーム %1: タイムスタンプ %2 秒が前のフレームの %3 秒より前です</translation>
    </message>
    <message>
        <source>frame %1: category &apos;%2&apos; has no numeric score</source>
        <translation>フレーム %1: カテゴリ &apos;%2&apos; に数値のスコアがありません</translation>
    </message>
    <message>
        <source>%1 of %2 frames have a timestamp: expected all or none</source>
        <translation>%2 フレーム中 %1 フレームにタイムスタンプがあります: すべてにあるか、どれにもないかのどちらかが必要です</translation>
    </message>
    <message>
        <source>MediaPipe blend-shape JSON, %1 frames</source>
        <translation>MediaPipe のブレンドシェイプ JSON、%1 フレーム</translation>
    </message>
    <message>
        <source>%1 frames without a face marked invalid (NaN)</source>
        <translation>顔のない %1 フレームを無効（NaN）にしました</translation>
    </message>
    <message>
        <source>%1 frames lacking some categories marked invalid (missing ones NaN)</source>
        <translation>一部のカテゴリがない %1 フレームを無効にしました（ないものは NaN）</translation>
    </message>
    <message>
        <source>timestamps from the frames; measured rate %1 Hz</source>
        <translation>タイムスタンプはフレームから。実測レート %1 Hz</translation>
    </message>
    <message>
        <source>frames carry no timestamps: %1 Hz assumed</source>
        <translation>フレームにタイムスタンプがありません: %1 Hz と仮定</translation>
    </message>
    <message>
        <source>expected an Audio2Face export object with &apos;facsNames&apos; and &apos;weightMat&apos;</source>
        <translation>&apos;facsNames&apos; と &apos;weightMat&apos; を持つ Audio2Face のエクスポートオブジェクトが必要です</translation>
    </message>
    <message>
        <source>numPoses is %1 but facsNames lists %2 names</source>
        <translation>numPoses は %1 ですが、facsNames には %2 個の名前があります</translation>
    </message>
    <message>
        <source>numFrames is %1 but weightMat has %2 rows</source>
        <translation>numFrames は %1 ですが、weightMat は %2 行です</translation>
    </message>
    <message>
        <source>expected a positive &apos;exportFps&apos;</source>
        <translation>正の &apos;exportFps&apos; が必要です</translation>
    </message>
    <message>
        <source>weightMat row %1 has %2 values, expected numPoses = %3</source>
        <translation>weightMat の %1 行目には %2 個の値があります。numPoses = %3 個が必要です</translation>
    </message>
    <message>
        <source>weightMat row %1, pose %2 (&apos;%3&apos;): expected a number</source>
        <translation>weightMat の %1 行目、ポーズ %2（&apos;%3&apos;）: 数値が必要です</translation>
    </message>
    <message>
        <source>Audio2Face JSON export, %1 frames x %2 poses at exportFps %3</source>
        <translation>Audio2Face の JSON エクスポート、%1 フレーム x %2 ポーズ、exportFps %3</translation>
    </message>
    <message>
        <source>not a JSON object: %1 at byte %2</source>
        <translation>JSON オブジェクトではありません: バイト %2 で %1</translation>
    </message>
    <message>
        <source>no &apos;Timecode&apos; column: not a Live Link Face CSV</source>
        <translation>&apos;Timecode&apos; 列がありません: Live Link Face の CSV ではありません</translation>
    </message>
    <message>
        <source>expected a date-time YYYY-MM-DD HH:MM:SS.ffffff in column &apos;Timecode&apos; like the first row, found &apos;%1&apos;</source>
        <translation>列 &apos;Timecode&apos; には最初の行と同じ日時 YYYY-MM-DD HH:MM:SS.ffffff が必要ですが、&apos;%1&apos; がありました</translation>
    </message>
    <message>
        <source>expected a timecode HH:MM:SS:FF.sss in column &apos;Timecode&apos;, found &apos;%1&apos;</source>
        <translation>列 &apos;Timecode&apos; にはタイムコード HH:MM:SS:FF.sss が必要ですが、&apos;%1&apos; がありました</translation>
    </message>
    <message>
        <source>expected a non-negative whole number in column &apos;%1&apos;, found &apos;%2&apos;</source>
        <translation>列 &apos;%1&apos; には 0 以上の整数が必要ですが、&apos;%2&apos; がありました</translation>
    </message>
    <message>
        <source>Live Link Face CSV, header &apos;%1&apos;%2</source>
        <translation>Live Link Face の CSV、ヘッダー &apos;%1&apos;%2</translation>
    </message>
    <message>
        <source>without a count column</source>
        <translation>カウント列なし</translation>
    </message>
    <message>
        <source>%1 rows with %2 = 0 (tracking lost) marked invalid, values NaN</source>
        <translation>%2 = 0（トラッキング喪失）の %1 行を無効にしました。値は NaN</translation>
    </message>
    <message>
        <source>%1 rows with missing values marked invalid (missing cells are NaN)</source>
        <translation>値の欠けた %1 行を無効にしました（欠けたセルは NaN）</translation>
    </message>
    <message>
        <source>date-time is earlier than the previous row&apos;s</source>
        <translation>日時が前の行より前です</translation>
    </message>
    <message>
        <source>date-time timecodes (the paper&apos;s preprocessed layout); measured %1 Hz, nominal %2 Hz</source>
        <translation>日時のタイムコード（論文の前処理済みレイアウト）。実測 %1 Hz、公称 %2 Hz</translation>
    </message>
    <message>
        <source>timecode rate %1 fps from %2</source>
        <translation>%2 からのタイムコードレート %1 fps</translation>
    </message>
    <message>
        <source>frame number %1 is above any timecode rate (at most 120 fps)</source>
        <translation>フレーム番号 %1 はどのタイムコードレートも超えています（最大 120 fps）</translation>
    </message>
    <message>
        <source>; uncertain: the take is shorter than one second</source>
        <translation>。不確か: テイクが 1 秒より短いためです</translation>
    </message>
    <message>
        <source>timecode is earlier than the previous row&apos;s</source>
        <translation>タイムコードが前の行より前です</translation>
    </message>
    <message>
        <source>timecode wraps past midnight %1 time(s): continued on the next day</source>
        <translation>タイムコードが午前 0 時を %1 回またいでいます: 翌日に続くものとしました</translation>
    </message>
    <message>
        <source>rows step %1 timecode frames: %2 samples/s on a %3 fps timecode</source>
        <translation>行は %1 タイムコードフレームずつ進みます: %3 fps のタイムコードで毎秒 %2 サンプル</translation>
    </message>
    <message>
        <source>measured rate %1 Hz ((N - 1) / span)</source>
        <translation>実測レート %1 Hz（(N - 1) / 区間）</translation>
    </message>
    <message>
        <source>starts at timecode %1</source>
        <translation>タイムコード %1 から始まります</translation>
    </message>
    <message>
        <source>nominal rate %1 Hz given by the caller</source>
        <translation>呼び出し側が指定した公称レート %1 Hz</translation>
    </message>
    <message>
        <source>no &apos;timestamp&apos; column (nor &apos;face&apos; of single-image output): not an OpenFace CSV</source>
        <translation>&apos;timestamp&apos; 列（単一画像出力の &apos;face&apos; 列も）がありません: OpenFace の CSV ではありません</translation>
    </message>
    <message>
        <source>columns &apos;%1&apos; and &apos;%2&apos; are the same action unit</source>
        <translation>列 &apos;%1&apos; と &apos;%2&apos; は同じアクションユニットです</translation>
    </message>
    <message>
        <source>single-image output: one row per detected face, no timestamps</source>
        <translation>単一画像の出力: 検出した顔ごとに 1 行、タイムスタンプなし</translation>
    </message>
    <message>
        <source>timestamp %1 s is earlier than the previous row&apos;s %2 s</source>
        <translation>タイムスタンプ %1 秒が前の行の %2 秒より前です</translation>
    </message>
    <message>
        <source>&apos;, &apos; separator</source>
        <translation>区切り &apos;, &apos;</translation>
    </message>
    <message>
        <source>&apos;,&apos; separator</source>
        <translation>区切り &apos;,&apos;</translation>
    </message>
    <message>
        <source>2018 header (no face_id, no gaze_angle)</source>
        <translation>2018 年のヘッダー（face_id なし、gaze_angle なし）</translation>
    </message>
    <message>
        <source>current header</source>
        <translation>現行のヘッダー</translation>
    </message>
    <message>
        <source>OpenFace CSV, %1; %2 AU columns, %3 channels</source>
        <translation>OpenFace の CSV、%1。AU 列 %2 個、チャンネル %3 個</translation>
    </message>
    <message>
        <source>%1 samples with success = 0 marked invalid (values kept)</source>
        <translation>success = 0 の %1 サンプルを無効にしました（値は保持）</translation>
    </message>
    <message>
        <source>%1 samples with confidence below %2 marked invalid (values kept)</source>
        <translation>confidence が %2 未満の %1 サンプルを無効にしました（値は保持）</translation>
    </message>
    <message>
        <source>%1 samples with empty or nan cells marked invalid (NaN)</source>
        <translation>空または nan のセルを含む %1 サンプルを無効（NaN）にしました</translation>
    </message>
    <message>
        <source>%1 rows of other faces than face_id %2 skipped</source>
        <translation>face_id %2 以外の顔の %1 行を読み飛ばしました</translation>
    </message>
    <message>
        <source>nominal rate %1 Hz measured from the timestamps as (N - 1) / span</source>
        <translation>タイムスタンプから (N - 1) / 区間 として測った公称レート %1 Hz</translation>
    </message>
    <message>
        <source>a rate above any face camera&apos;s: the timestamps may count frames of an image sequence, not seconds</source>
        <translation>どの顔カメラよりも高いレートです: タイムスタンプが秒ではなく画像シーケンスのフレームを数えている可能性があります</translation>
    </message>
    <message>
        <source>expected the header Filename,Timecode</source>
        <translation>ヘッダー Filename,Timecode が必要です</translation>
    </message>
    <message>
        <source>expected %1 fields as in the header, found %2</source>
        <translation>ヘッダーと同じ %1 個のフィールドが必要ですが、%2 個でした</translation>
    </message>
    <message>
        <source>expected a timecode HH:MM:SS:FF, found &apos;%1&apos;</source>
        <translation>タイムコード HH:MM:SS:FF が必要ですが、&apos;%1&apos; がありました</translation>
    </message>
    <message>
        <source>cannot open: no such file</source>
        <translation>開けません: ファイルがありません</translation>
    </message>
    <message>
        <source>OpenCV&apos;s FFmpeg backend cannot open this file as a video</source>
        <translation>OpenCV の FFmpeg バックエンドではこのファイルを動画として開けません</translation>
    </message>
    <message>
        <source>the video reports no frame rate</source>
        <translation>動画がフレームレートを報告しません</translation>
    </message>
    <message>
        <source>the video reports no frames</source>
        <translation>動画がフレーム数を報告しません</translation>
    </message>
    <message>
        <source>no X display (DISPLAY is not set): VTK on this system renders through GLX only; run under xvfb-run</source>
        <translation>X ディスプレイがありません（DISPLAY が未設定）: このシステムの VTK は GLX でしか描画しません。xvfb-run の下で実行してください</translation>
    </message>
    <message>
        <source>the X display %1 cannot be opened</source>
        <translation>X ディスプレイ %1 を開けません</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>正解データ</translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation>予測</translation>
    </message>
    <message>
        <source>not an `aubs agree --json` output (expected &quot;frames&quot; and a &quot;labels&quot; array)</source>
        <translation>`aubs agree --json` の出力ではありません（&quot;frames&quot; と &quot;labels&quot; 配列が必要です）</translation>
    </message>
    <message>
        <source>only the channels asked for were read: %1</source>
        <translation>要求したチャンネルだけを読みました: %1</translation>
    </message>
    <message>
        <source>only the channels asked for were read: %1 columns skipped</source>
        <translation>要求したチャンネルだけを読みました: %1 列を読み飛ばしました</translation>
    </message>
    <message>
        <source>no such file or folder (expected an .eaf file or a folder of them)</source>
        <translation>そのようなファイルやフォルダーはありません（.eaf ファイルかそのフォルダーが必要です）</translation>
    </message>
    <message>
        <source>no tier &apos;%1&apos;</source>
        <translation>ティア &apos;%1&apos; がありません</translation>
    </message>
    <message>
        <source>no annotations for recording %1 (expected %1.eaf)</source>
        <translation>収録 %1 のアノテーションがありません（%1.eaf が必要です）</translation>
    </message>
    <message>
        <source>%1; the file has the tiers: %2</source>
        <translation>%1。ファイルにあるティア: %2</translation>
    </message>
    <message>
        <source>text after the closing quote of field %1</source>
        <translation>フィールド %1 の閉じ引用符の後にテキストがあります</translation>
    </message>
    <message>
        <source>the quote opened in field %1 is never closed</source>
        <translation>フィールド %1 で開いた引用符が閉じられていません</translation>
    </message>
    <message>
        <source>&apos;%1&apos; in column &apos;%2&apos; is outside float32 range (magnitude at most 3.4e38)</source>
        <translation>列 &apos;%2&apos; の &apos;%1&apos; は float32 の範囲外です（絶対値は最大 3.4e38）</translation>
    </message>
    <message>
        <source>unrecognised format: expected an OpenFace, Live Link Face, blend-shape CSV, EmoTalk .npy, MediaPipe or Audio2Face file, or a raw Live Link Face capture</source>
        <translation>認識できない形式です: OpenFace、Live Link Face、ブレンドシェイプ CSV、EmoTalk .npy、MediaPipe、Audio2Face のファイル、または Live Link Face の生キャプチャが必要です</translation>
    </message>
    <message>
        <source>is a device, not a file</source>
        <translation>ファイルではなくデバイスです</translation>
    </message>
    <message>
        <source>the pipe (FIFO) gave no data</source>
        <translation>パイプ（FIFO）からデータが来ませんでした</translation>
    </message>
    <message>
        <source>expected a whole number (%1), found &apos;%2&apos;</source>
        <translation>整数（%1）が必要ですが、&apos;%2&apos; がありました</translation>
    </message>
    <message>
        <source>expected KIND,index,timestamp,timescale,... (at least 4 fields), found %1</source>
        <translation>KIND,index,timestamp,timescale,...（4 フィールド以上）が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>expected blend-shape row index %1, found %2</source>
        <translation>ブレンドシェイプの行番号 %1 が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>expected the timescale %1 of the first row (a positive number), found %2</source>
        <translation>最初の行と同じタイムスケール %1（正の数）が必要ですが、%2 でした</translation>
    </message>
    <message>
        <source>timestamp is earlier than the previous row&apos;s</source>
        <translation>タイムスタンプが前の行より前です</translation>
    </message>
    <message>
        <source>take.json ignored: %1</source>
        <translation>take.json を無視しました: %1</translation>
    </message>
    <message>
        <source>frame_log.csv ignored: %1</source>
        <translation>frame_log.csv を無視しました: %1</translation>
    </message>
    <message>
        <source>%1 has no positive &apos;videoTargetFrameRate&apos;: timecode rate inferred</source>
        <translation>%1 に正の &apos;videoTargetFrameRate&apos; がありません: タイムコードレートを推定しました</translation>
    </message>
    <message>
        <source>%1 ignored: its %2 fps has no frame number %3</source>
        <translation>%1 を無視しました: その %2 fps にはフレーム番号 %3 がありません</translation>
    </message>
    <message>
        <source>timecode rate %1 fps inferred from the largest frame number %2%3</source>
        <translation>最大のフレーム番号 %2 からタイムコードレート %1 fps を推定しました%3</translation>
    </message>
    <message>
        <source> (no take.json)</source>
        <translation>（take.json なし）</translation>
    </message>
    <message>
        <source>row times from the host clock in %1</source>
        <translation>行の時刻は %1 のホストクロックから</translation>
    </message>
    <message>
        <source>%1 ignored: %2 blend-shape lines for %3 rows</source>
        <translation>%1 を無視しました: %3 行に対してブレンドシェイプの行が %2 行あります</translation>
    </message>
    <message>
        <source>the container promises %1 frames but none can be read: the file is damaged or truncated</source>
        <translation>コンテナには %1 フレームあるはずですが 1 フレームも読めません: ファイルが壊れているか途中で切れています</translation>
    </message>
    <message>
        <source>the container promises %1 frames but only the first %2 can be read: the file is truncated</source>
        <translation>コンテナには %1 フレームあるはずですが最初の %2 フレームしか読めません: ファイルが途中で切れています</translation>
    </message>
</context>
<context>
    <name>aubs::AgreementView</name>
    <message>
        <source>OpenFace intensity (0-5) from which an AU counts as present</source>
        <translation>AU が出現しているとみなす OpenFace の強度（0～5）のしきい値</translation>
    </message>
    <message>
        <source>Coding:</source>
        <translation>コーディング:</translation>
    </message>
    <message>
        <source>against</source>
        <translation>比較対象:</translation>
    </message>
    <message>
        <source>threshold</source>
        <translation>しきい値</translation>
    </message>
    <message>
        <source>The coding tier taken as the reference (precision and recall count against it)</source>
        <translation>基準とするコーディングのティア（適合率と再現率はこれを基準に数えます）</translation>
    </message>
    <message>
        <source>An OpenFace track (AU presence, or intensity at the threshold) or a second coder&apos;s tier</source>
        <translation>OpenFace のトラック（AU の有無、またはしきい値での強度）、または 2 人目のコーダーのティア</translation>
    </message>
    <message>
        <source>AU / label</source>
        <translation>AU / ラベル</translation>
    </message>
    <message>
        <source>kappa</source>
        <translation>カッパ</translation>
    </message>
    <message>
        <source>precision</source>
        <translation>適合率</translation>
    </message>
    <message>
        <source>recall</source>
        <translation>再現率</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>events ref.</source>
        <translation>イベント（基準）</translation>
    </message>
    <message>
        <source>events other</source>
        <translation>イベント（比較）</translation>
    </message>
    <message>
        <source>matched</source>
        <translation>一致</translation>
    </message>
    <message>
        <source>|onset| s</source>
        <translation>|オンセット| s</translation>
    </message>
    <message>
        <source>|offset| s</source>
        <translation>|オフセット| s</translation>
    </message>
    <message>
        <source>%1: OpenFace presence (AUxx_c)</source>
        <translation>%1: OpenFace の有無 (AUxx_c)</translation>
    </message>
    <message>
        <source>%1: OpenFace intensity (AUxx_r ≥ threshold)</source>
        <translation>%1: OpenFace の強度 (AUxx_r ≥ しきい値)</translation>
    </message>
    <message>
        <source>tier %1 (second coder)</source>
        <translation>ティア %1（2 人目のコーダー）</translation>
    </message>
    <message>
        <source>Add a coding tier (e.g. New FACS tier) to compare.</source>
        <translation>比較するにはコーディングのティアを追加してください（例: 新しい FACS ティア）。</translation>
    </message>
    <message>
        <source>Nothing to compare with: load an OpenFace CSV or add a second tier.</source>
        <translation>比較対象がありません: OpenFace の CSV を読み込むか、2 つ目のティアを追加してください。</translation>
    </message>
    <message>
        <source>The compared tier no longer exists.</source>
        <translation>比較していたティアはもう存在しません。</translation>
    </message>
    <message>
        <source>%1 frames compared</source>
        <translation>%1 フレームを比較</translation>
    </message>
    <message>
        <source>, %1 OpenFace frames left out (tracking failed)</source>
        <translation>、OpenFace の %1 フレームを除外（トラッキング失敗）</translation>
    </message>
    <message>
        <source>. Kappa: Cohen&apos;s, frame by frame; precision and recall take the coding as truth; onset/offset: mean error of matched events.</source>
        <translation>。カッパ: Cohen のカッパ係数（フレームごと）。適合率と再現率はコーディングを正解とみなします。オンセット / オフセット: 一致したイベントの平均誤差。</translation>
    </message>
</context>
<context>
    <name>aubs::AnnotationList</name>
    <message>
        <source>Search tiers, labels and text</source>
        <translation>ティア、ラベル、テキストを検索</translation>
    </message>
</context>
<context>
    <name>aubs::AnnotationPanel</name>
    <message>
        <source>New tier</source>
        <translation>新しいティア</translation>
    </message>
    <message>
        <source>Tier name:</source>
        <translation>ティア名:</translation>
    </message>
    <message>
        <source>New point tier</source>
        <translation>新しいポイントティア</translation>
    </message>
    <message>
        <source>New FACS tier</source>
        <translation>新しい FACS ティア</translation>
    </message>
    <message>
        <source>Coder or tier name:</source>
        <translation>コーダー名またはティア名:</translation>
    </message>
    <message>
        <source>FACS</source>
        <translation>FACS</translation>
    </message>
    <message>
        <source>Label: </source>
        <translation>ラベル: </translation>
    </message>
    <message>
        <source>The label new annotations get (drag in a row, or Enter to start and end one while playing). A vocabulary entry&apos;s key does the same with its label.</source>
        <translation>新しいアノテーションに付くラベル（行内をドラッグするか、再生中に Enter で開始・終了）。語彙の項目のキーを押すと、その項目のラベルで同じことができます。</translation>
    </message>
    <message>
        <source>Import ELAN…</source>
        <translation>ELAN をインポート…</translation>
    </message>
    <message>
        <source>Import ELAN file</source>
        <translation>ELAN ファイルのインポート</translation>
    </message>
    <message>
        <source>ELAN files (*.eaf)</source>
        <translation>ELAN ファイル (*.eaf)</translation>
    </message>
    <message>
        <source>Export ELAN…</source>
        <translation>ELAN をエクスポート…</translation>
    </message>
    <message>
        <source>Export ELAN file</source>
        <translation>ELAN ファイルのエクスポート</translation>
    </message>
    <message>
        <source>Export table…</source>
        <translation>表をエクスポート…</translation>
    </message>
    <message>
        <source>Export annotations as a table</source>
        <translation>アノテーションを表としてエクスポート</translation>
    </message>
    <message>
        <source>Tab-delimited text (*.txt *.tsv);;CSV (*.csv)</source>
        <translation>タブ区切りテキスト (*.txt *.tsv);;CSV (*.csv)</translation>
    </message>
    <message>
        <source>%1 (key %2)</source>
        <translation>%1（キー %2）</translation>
    </message>
    <message>
        <source>New FACS tier %1</source>
        <translation>新しい FACS ティア %1</translation>
    </message>
    <message>
        <source>Imported %1.</source>
        <translation>%1 をインポートしました。</translation>
    </message>
    <message>
        <source>Imported %1. %2</source>
        <translation>%1 をインポートしました。%2</translation>
    </message>
    <message>
        <source>Exported %1.</source>
        <translation>%1 をエクスポートしました。</translation>
    </message>
    <message>
        <source>Exported %1. %2</source>
        <translation>%1 をエクスポートしました。%2</translation>
    </message>
    <message>
        <source>List</source>
        <translation>一覧</translation>
    </message>
    <message>
        <source>Agreement</source>
        <translation>一致度</translation>
    </message>
    <message>
        <source>Vocabulary…</source>
        <translation>語彙…</translation>
    </message>
    <message>
        <source>The current tier&apos;s labels, their keys and colours</source>
        <translation>現在のティアのラベル、キー、色</translation>
    </message>
    <message>
        <source>Vocabulary of %1</source>
        <translation>%1 の語彙</translation>
    </message>
    <message numerus="yes">
        <source>Vocabulary %1: %n label(s).</source>
        <translation>
            <numerusform>語彙 %1：ラベル %n 個。</numerusform>
        </translation>
    </message>
    <message>
        <source>Add a tier first: a vocabulary belongs to a tier.</source>
        <translation>先にティアを追加してください。語彙はティアに属します。</translation>
    </message>
</context>
<context>
    <name>aubs::AnnotationTableModel</name>
    <message>
        <source>Tier</source>
        <translation>ティア</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>開始 (s)</translation>
    </message>
    <message>
        <source>End (s)</source>
        <translation>終了 (s)</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>長さ (s)</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>ラベル</translation>
    </message>
    <message>
        <source>Text</source>
        <translation>テキスト</translation>
    </message>
</context>
<context>
    <name>aubs::AnnotationTracksView</name>
    <message>
        <source>No annotation tiers: add one with the toolbar, or import an ELAN file.</source>
        <translation>アノテーションのティアがありません: ツールバーで追加するか、ELAN ファイルをインポートしてください。</translation>
    </message>
    <message>
        <source>FACS</source>
        <translation>FACS</translation>
    </message>
    <message>
        <source>points</source>
        <translation>ポイント</translation>
    </message>
</context>
<context>
    <name>aubs::AtomicWrite</name>
    <message>
        <source>unknown error</source>
        <translation>不明なエラー</translation>
    </message>
    <message>
        <source>is a folder, not a file</source>
        <translation>ファイルではなくフォルダーです</translation>
    </message>
    <message>
        <source>is read-only (mode %1): not replaced</source>
        <translation>読み取り専用です（モード %1）: 置き換えませんでした</translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation>書き込めません: %1</translation>
    </message>
    <message>
        <source>is also an input (%1): an output never replaces an input</source>
        <translation>入力でもあります（%1）: 出力が入力を置き換えることはありません</translation>
    </message>
    <message>
        <source>is a file inside the input folder %1: an output never replaces an input</source>
        <translation>入力フォルダー %1 の中のファイルです: 出力が入力を置き換えることはありません</translation>
    </message>
    <message>
        <source>is or shares an input folder (%1): its files could replace inputs; choose a folder apart from the inputs</source>
        <translation>入力フォルダー（%1）そのものか、それと重なっています: そのファイルが入力を置き換えるおそれがあります。入力とは別のフォルダーを選んでください</translation>
    </message>
</context>
<context>
    <name>aubs::AudioPanel</name>
    <message>
        <source>Mute</source>
        <translation>ミュート</translation>
    </message>
    <message>
        <source>Volume</source>
        <translation>音量</translation>
    </message>
    <message>
        <source>the waveform shows the first %1 hours</source>
        <translation>波形は最初の %1 時間だけを表示します</translation>
    </message>
    <message>
        <source>no video with audio in the recording</source>
        <translation>収録に音声付きのビデオがありません</translation>
    </message>
    <message>
        <source>has no audio stream</source>
        <translation>音声ストリームがありません</translation>
    </message>
    <message>
        <source>Silent: %1</source>
        <translation>無音: %1</translation>
    </message>
    <message>
        <source>Reading the audio ...</source>
        <translation>音声を読み込んでいます…</translation>
    </message>
    <message>
        <source>reading the audio ...</source>
        <translation>音声を読み込んでいます…</translation>
    </message>
    <message>
        <source>%1 Hz, %2 s, starts %3 ms after the video</source>
        <translation>%1 Hz、%2 秒、ビデオの %3 ms 後に開始</translation>
    </message>
</context>
<context>
    <name>aubs::AudioPlayer</name>
    <message>
        <source>no audio output device</source>
        <translation>音声出力デバイスがありません</translation>
    </message>
    <message>
        <source>no audio</source>
        <translation>音声なし</translation>
    </message>
    <message>
        <source>muted</source>
        <translation>ミュート中</translation>
    </message>
    <message>
        <source>muted: speed outside %1x-%2x</source>
        <translation>ミュート中: 速度が %1x〜%2x の範囲外です</translation>
    </message>
    <message>
        <source>the audio device cannot play %1 Hz float</source>
        <translation>音声デバイスは %1 Hz の浮動小数点音声を再生できません</translation>
    </message>
</context>
<context>
    <name>aubs::AvatarPanel</name>
    <message>
        <source>Front</source>
        <translation>正面</translation>
    </message>
    <message>
        <source>Three-quarter</source>
        <translation>斜め前</translation>
    </message>
    <message>
        <source>Profile</source>
        <translation>横顔</translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation>並べて表示</translation>
    </message>
    <message>
        <source>Error overlay</source>
        <translation>誤差の重ね表示</translation>
    </message>
    <message>
        <source>Each prediction coloured by its per-vertex distance from the ground truth (blue 0, red the largest)</source>
        <translation>各予測を正解データとの頂点ごとの距離で色分け（青が 0、赤が最大）</translation>
    </message>
    <message>
        <source>This avatar has no %1</source>
        <translation>このアバターには %1 がありません</translation>
    </message>
    <message>
        <source>Avatar…</source>
        <translation>アバター…</translation>
    </message>
    <message>
        <source>Show another glTF avatar (.glb, .gltf): a head or a full-body figure, framed on its face</source>
        <translation>別の glTF アバター（.glb、.gltf）を表示します: 頭部だけでも全身でも、顔を中心に表示します</translation>
    </message>
    <message>
        <source>Open an avatar</source>
        <translation>アバターを開く</translation>
    </message>
    <message>
        <source>glTF avatars (*.glb *.gltf)</source>
        <translation>glTF アバター (*.glb *.gltf)</translation>
    </message>
    <message>
        <source>Whole figure</source>
        <translation>全身</translation>
    </message>
    <message>
        <source>Frame the whole avatar instead of its face</source>
        <translation>顔ではなくアバター全体を画面に収めます</translation>
    </message>
</context>
<context>
    <name>aubs::AvatarView</name>
    <message>
        <source>%1: error vs %2</source>
        <translation>%1: %2 との誤差</translation>
    </message>
</context>
<context>
    <name>aubs::ChannelList</name>
    <message>
        <source>Eyes</source>
        <translation>目</translation>
    </message>
    <message>
        <source>Brows</source>
        <translation>眉</translation>
    </message>
    <message>
        <source>Jaw</source>
        <translation>顎</translation>
    </message>
    <message>
        <source>Mouth</source>
        <translation>口</translation>
    </message>
    <message>
        <source>Cheeks</source>
        <translation>頬</translation>
    </message>
    <message>
        <source>Nose</source>
        <translation>鼻</translation>
    </message>
    <message>
        <source>Tongue</source>
        <translation>舌</translation>
    </message>
    <message>
        <source>Head</source>
        <translation>頭部</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>その他</translation>
    </message>
    <message>
        <source>Action units</source>
        <translation>アクションユニット</translation>
    </message>
    <message>
        <source>Filter channels (e.g. smile, AU12, Left)</source>
        <translation>チャンネルを絞り込む（例: smile, AU12, Left）</translation>
    </message>
    <message>
        <source>Check channels to plot them, or drag them onto a plot to overlay them.</source>
        <translation>チェックしたチャンネルをプロットします。プロットへドラッグすると重ねて表示します。</translation>
    </message>
    <message>
        <source>All 52</source>
        <translation>52 個すべて</translation>
    </message>
    <message>
        <source>Show every ARKit blend shape as small multiples</source>
        <translation>ARKit のブレンドシェイプをすべて小さなグラフの一覧で表示</translation>
    </message>
    <message>
        <source>None</source>
        <translation>なし</translation>
    </message>
</context>
<context>
    <name>aubs::CurvesWidget</name>
    <message>
        <source>&lt;small&gt;shaded: error against ground truth&lt;/small&gt;</source>
        <translation>&lt;small&gt;塗りつぶし: 正解データとの誤差&lt;/small&gt;</translation>
    </message>
    <message>
        <source>Shade the error against ground truth</source>
        <translation>正解データとの誤差を塗りつぶす</translation>
    </message>
    <message>
        <source>Fit the whole recording</source>
        <translation>録画全体を表示</translation>
    </message>
    <message>
        <source>Remove overlays from %1</source>
        <translation>%1 の重ね表示を外す</translation>
    </message>
    <message>
        <source>Hide %1</source>
        <translation>%1 を隠す</translation>
    </message>
    <message>
        <source>%1 − ground truth</source>
        <translation>%1 − 正解データ</translation>
    </message>
    <message>
        <source>Set cursor A here (Shift+click)</source>
        <translation>ここにカーソル A を置く（Shift+クリック）</translation>
    </message>
    <message>
        <source>Set cursor B here (Ctrl+click)</source>
        <translation>ここにカーソル B を置く（Ctrl+クリック）</translation>
    </message>
    <message>
        <source>Clear the A/B cursors</source>
        <translation>A/B カーソルを消す</translation>
    </message>
    <message>
        <source>Show prediction − ground truth on %1</source>
        <translation>%1 に予測 − 正解データを表示</translation>
    </message>
</context>
<context>
    <name>aubs::DatasetModel</name>
    <message>
        <source>Participant</source>
        <translation>参加者</translation>
    </message>
    <message>
        <source>Volume</source>
        <translation>音量</translation>
    </message>
    <message>
        <source>Script</source>
        <translation>スクリプト</translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation>予測</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>フレーム</translation>
    </message>
</context>
<context>
    <name>aubs::DatasetPanel</name>
    <message>
        <source>All participants</source>
        <translation>すべての参加者</translation>
    </message>
    <message>
        <source>All volumes</source>
        <translation>すべての音量</translation>
    </message>
    <message>
        <source>All scripts</source>
        <translation>すべてのスクリプト</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>Open folder…</source>
        <translation>フォルダーを開く…</translation>
    </message>
    <message>
        <source>A folder holding the ground-truth folder and prediction folders (files named _pred_&lt;key&gt;)</source>
        <translation>正解データのフォルダーと予測のフォルダー（ファイル名 _pred_&lt;key&gt;）を含むフォルダー</translation>
    </message>
    <message>
        <source>Ground truth…</source>
        <translation>正解データ…</translation>
    </message>
    <message>
        <source>Add predictions…</source>
        <translation>予測を追加…</translation>
    </message>
    <message>
        <source>Reload</source>
        <translation>再読み込み</translation>
    </message>
    <message>
        <source>Paper mode</source>
        <translation>論文モード</translation>
    </message>
    <message>
        <source>Time mode</source>
        <translation>時間モード</translation>
    </message>
    <message>
        <source>Paper: frames by index, truncated to the shorter file. Time: predictions interpolated at the ground truth&apos;s times.</source>
        <translation>論文: フレームを番号で対応付け、短い方のファイルに合わせて切り詰めます。時間: 予測を正解データの時刻で補間します。</translation>
    </message>
    <message>
        <source>Filter by key or prediction…</source>
        <translation>キーまたは予測で絞り込み…</translation>
    </message>
    <message>
        <source>Double-click a recording to open it in the studio.</source>
        <translation>収録をダブルクリックするとスタジオで開きます。</translation>
    </message>
    <message>
        <source>File</source>
        <translation>ファイル</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>問題</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>収録</translation>
    </message>
    <message>
        <source>Per label</source>
        <translation>ラベル別</translation>
    </message>
    <message>
        <source>Problems</source>
        <translation>問題</translation>
    </message>
    <message>
        <source>Scored %1 of %2 recordings…</source>
        <translation>%2 件中 %1 件の収録を評価しました…</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>キャンセルしています…</translation>
    </message>
    <message>
        <source>Choose the ground-truth folder.</source>
        <translation>正解データのフォルダーを選んでください。</translation>
    </message>
    <message>
        <source>Add a prediction folder.</source>
        <translation>予測のフォルダーを追加してください。</translation>
    </message>
    <message>
        <source>Finding and pairing files…</source>
        <translation>ファイルを探して対応付けています…</translation>
    </message>
    <message>
        <source>Could not open</source>
        <translation>開けませんでした</translation>
    </message>
    <message>
        <source>Ground truth without prediction</source>
        <translation>予測のない正解データ</translation>
    </message>
    <message>
        <source>%1: predictions without ground truth</source>
        <translation>%1: 正解データのない予測</translation>
    </message>
    <message>
        <source>Names the key pattern does not match</source>
        <translation>キーのパターンに一致しない名前</translation>
    </message>
    <message>
        <source>Keys found twice</source>
        <translation>重複したキー</translation>
    </message>
    <message>
        <source>Could not be read</source>
        <translation>読み込めなかったファイル</translation>
    </message>
    <message numerus="yes">
        <source>, %n file(s) could not be read</source>
        <translation>
            <numerusform>、%n 個のファイルを読み込めませんでした</numerusform>
        </translation>
    </message>
    <message>
        <source>Cancelled: %1 of %2 recordings scored%3.</source>
        <translation>キャンセルしました: %2 件中 %1 件の収録を評価済み%3。</translation>
    </message>
    <message numerus="yes">
        <source>%n recording(s) paired, scored in %1 s%2.</source>
        <translation>
            <numerusform>%n 件の収録を対応付け、%1 秒で評価しました%2。</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing loaded: see Problems.</source>
        <translation>何も読み込まれませんでした: 「問題」を見てください。</translation>
    </message>
    <message>
        <source>Problems (%1)</source>
        <translation>問題 (%1)</translation>
    </message>
    <message numerus="yes">
        <source>%1, mean of %n shown recording(s): %2</source>
        <translation>
            <numerusform>%1、表示中の %n 件の収録の平均: %2</numerusform>
        </translation>
    </message>
    <message>
        <source>No data set: open a folder, or choose the ground truth and prediction folders.</source>
        <translation>データセットがありません: フォルダーを開くか、正解データと予測のフォルダーを選んでください。</translation>
    </message>
    <message>
        <source>Folder: %1</source>
        <translation>フォルダー: %1</translation>
    </message>
    <message>
        <source>Ground truth: %1
Predictions: %2</source>
        <translation>正解データ: %1
予測: %2</translation>
    </message>
    <message>
        <source>none yet</source>
        <translation>まだありません</translation>
    </message>
    <message>
        <source>Could not be opened</source>
        <translation>開けなかった収録</translation>
    </message>
    <message>
        <source>Open a data set folder</source>
        <translation>データセットのフォルダーを開く</translation>
    </message>
    <message>
        <source>Ground-truth folder</source>
        <translation>正解データのフォルダー</translation>
    </message>
    <message>
        <source>Prediction folder</source>
        <translation>予測のフォルダー</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>%1 を開いています…</translation>
    </message>
</context>
<context>
    <name>aubs::DatasetRecording</name>
    <message>
        <source>ground truth</source>
        <translation>正解データ</translation>
    </message>
</context>
<context>
    <name>aubs::DatasetSources</name>
    <message>
        <source>no such folder</source>
        <translation>フォルダーがありません</translation>
    </message>
    <message>
        <source>expected one ground-truth folder and prediction folders (files named _pred_&lt;key&gt;) beside it; found %1 ground-truth and %2 prediction folders. Choose the folders one by one instead.</source>
        <translation>正解データのフォルダー 1 つと、その横に予測のフォルダー（ファイル名 _pred_&lt;key&gt;）が必要です。正解データのフォルダーが %1 個、予測のフォルダーが %2 個見つかりました。フォルダーを 1 つずつ選んでください。</translation>
    </message>
</context>
<context>
    <name>aubs::LabelMetricsModel</name>
    <message>
        <source>Prediction</source>
        <translation>予測</translation>
    </message>
    <message>
        <source>Tier</source>
        <translation>ティア</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>ラベル</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>収録</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>フレーム</translation>
    </message>
</context>
<context>
    <name>aubs::LagPanel</name>
    <message>
        <source>paper: the paper&apos;s raw cross-correlation on frame indices; ncc: a correlation coefficient per lag; ncc-time: ncc on the timestamps (different rates)</source>
        <translation>paper: 論文の生の相互相関（フレーム番号上）。ncc: ラグごとの相関係数。ncc-time: タイムスタンプ上の ncc（レートが異なる場合）</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>The blend-shape track&apos;s offset on the clock, in seconds</source>
        <translation>時計上でのブレンドシェイプのトラックのオフセット（秒）</translation>
    </message>
    <message>
        <source>&amp;Estimate</source>
        <translation>推定(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Apply</source>
        <translation>適用(&amp;A)</translation>
    </message>
    <message>
        <source>Estimate the lag with the chosen method (Ctrl+E)</source>
        <translation>選んだ方法でラグを推定（Ctrl+E）</translation>
    </message>
    <message>
        <source>Set the estimated offset on the blend-shape track (Ctrl+Return); undoable</source>
        <translation>推定したオフセットをブレンドシェイプのトラックに設定（Ctrl+Return）。元に戻せます</translation>
    </message>
    <message>
        <source>AU track</source>
        <translation>AU トラック</translation>
    </message>
    <message>
        <source>Blend-shape track</source>
        <translation>ブレンドシェイプのトラック</translation>
    </message>
    <message>
        <source>Channels</source>
        <translation>チャンネル</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>[ ] one frame, Shift+[ ] 1 ms, or drag the blend-shape curve</source>
        <translation>[ ] で 1 フレーム、Shift+[ ] で 1 ms、またはブレンドシェイプのカーブをドラッグ</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>オフセット</translation>
    </message>
    <message>
        <source>clock time (s)</source>
        <translation>時計の時刻 (s)</translation>
    </message>
    <message>
        <source>correlation</source>
        <translation>相関</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>The chosen tracks have none of the channel pairs (e.g. AU26_r in the AU track and jawOpen in the blend-shape track).</source>
        <translation>選んだトラックにはどのチャンネルの組もありません（例: AU トラックの AU26_r とブレンドシェイプのトラックの jawOpen）。</translation>
    </message>
    <message>
        <source>%1 / 5 (%2)</source>
        <translation>%1 / 5 (%2)</translation>
    </message>
    <message>
        <source>%1 (%2), drag to shift</source>
        <translation>%1 (%2)、ドラッグでずらす</translation>
    </message>
    <message>
        <source>No estimate yet: press Estimate (Ctrl+E).</source>
        <translation>まだ推定していません: 「推定」を押してください（Ctrl+E）。</translation>
    </message>
    <message>
        <source>Choose an AU track, a blend-shape track and a channel pair first.</source>
        <translation>先に AU トラック、ブレンドシェイプのトラック、チャンネルの組を選んでください。</translation>
    </message>
    <message>
        <source>Unknown method %1.</source>
        <translation>不明な方法です: %1。</translation>
    </message>
    <message>
        <source>Could not estimate the lag: %1</source>
        <translation>ラグを推定できませんでした: %1</translation>
    </message>
    <message>
        <source>max lag %1 frames at %2 Hz (refined %3) · delay %4 s · offset %5 s · peak NCC %6 · peak ratio %7</source>
        <translation>最大ラグ %1 フレーム（%2 Hz、精密化後 %3）· 遅延 %4 秒 · オフセット %5 秒 · ピーク NCC %6 · ピーク比 %7</translation>
    </message>
    <message>
        <source>no other peak</source>
        <translation>他のピークなし</translation>
    </message>
    <message>
        <source>lag (frames)</source>
        <translation>ラグ（フレーム）</translation>
    </message>
    <message>
        <source>peak at %1 frames</source>
        <translation>ピーク: %1 フレーム</translation>
    </message>
    <message>
        <source>lag (frames at %1 Hz; %2)</source>
        <translation>ラグ（フレーム、%1 Hz。%2）</translation>
    </message>
    <message>
        <source>Nothing to apply: estimate the lag first.</source>
        <translation>適用するものがありません: 先にラグを推定してください。</translation>
    </message>
    <message>
        <source>Choose a blend-shape track first.</source>
        <translation>先にブレンドシェイプのトラックを選んでください。</translation>
    </message>
</context>
<context>
    <name>aubs::LivePanel</name>
    <message>
        <source>Address to listen on: 0.0.0.0 for every IPv4 address, :: for IPv6 too, 127.0.0.1 for this machine only.</source>
        <translation>待ち受けるアドレス: 0.0.0.0 ならすべての IPv4 アドレス、:: なら IPv6 も、127.0.0.1 ならこのマシンだけ。</translation>
    </message>
    <message>
        <source>Listen</source>
        <translation>待ち受け</translation>
    </message>
    <message>
        <source>take folder (created; default: a new folder in Documents/aubs-takes)</source>
        <translation>テイクのフォルダー（作成されます。既定: Documents/aubs-takes の新しいフォルダー）</translation>
    </message>
    <message>
        <source>camera: /dev/video0, a video file as a stand-in, or empty for none</source>
        <translation>カメラ: /dev/video0、代わりのビデオファイル、または空欄でなし</translation>
    </message>
    <message>
        <source>microphone</source>
        <translation>マイク</translation>
    </message>
    <message>
        <source>Record the default audio input beside the take.</source>
        <translation>既定の音声入力をテイクと一緒に録音します。</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>録画</translation>
    </message>
    <message>
        <source>Subject</source>
        <translation>サブジェクト</translation>
    </message>
    <message>
        <source>From</source>
        <translation>送信元</translation>
    </message>
    <message>
        <source>Packets</source>
        <translation>パケット</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <source>Lost</source>
        <translation>欠落</translation>
    </message>
    <message>
        <source>Repeated</source>
        <translation>重複</translation>
    </message>
    <message>
        <source>Out of order</source>
        <translation>順序違い</translation>
    </message>
    <message>
        <source>Stream</source>
        <translation>ストリーム</translation>
    </message>
    <message>
        <source>Take</source>
        <translation>テイク</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>Audio</source>
        <translation>音声</translation>
    </message>
    <message>
        <source>phone %1 (%2) from %3</source>
        <translation>%3 からの端末 %1（%2）</translation>
    </message>
    <message>
        <source>unfinished take recovered: %1</source>
        <translation>未完了のテイクを復元しました: %1</translation>
    </message>
    <message>
        <source>stopped listening</source>
        <translation>待ち受けを停止しました</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an IPv4 or IPv6 address</source>
        <translation>&apos;%1&apos; は IPv4 でも IPv6 のアドレスでもありません</translation>
    </message>
    <message>
        <source>listening on %1 port %2</source>
        <translation>%1 のポート %2 で待ち受け中</translation>
    </message>
    <message>
        <source>recording without the camera: %1</source>
        <translation>カメラなしで録画しています: %1</translation>
    </message>
    <message>
        <source>recording without the microphone: %1</source>
        <translation>マイクなしで録画しています: %1</translation>
    </message>
    <message>
        <source>recording into %1</source>
        <translation>%1 に録画しています</translation>
    </message>
    <message>
        <source>audio: %1 s in %2</source>
        <translation>音声: %2 に %1 秒</translation>
    </message>
    <message>
        <source>take stopped: no sample arrived</source>
        <translation>テイクを停止しました: サンプルが届きませんでした</translation>
    </message>
    <message>
        <source>take added to the session, its project saved as %1</source>
        <translation>テイクをセッションに追加し、そのプロジェクトを %1 として保存しました</translation>
    </message>
    <message>
        <source>Stop listening</source>
        <translation>待ち受けを停止</translation>
    </message>
    <message>
        <source>Stop (%1 rows)</source>
        <translation>停止（%1 行）</translation>
    </message>
    <message>
        <source>%1 (silent)</source>
        <translation>%1（無音）</translation>
    </message>
    <message>
        <source>%1 datagrams, none refused</source>
        <translation>データグラム %1 個、拒否なし</translation>
    </message>
    <message>
        <source>%1 datagrams, %2 refused; last: %3</source>
        <translation>データグラム %1 個、拒否 %2 個。最後: %3</translation>
    </message>
</context>
<context>
    <name>aubs::MetricHeader</name>
    <message>
        <source>RMSE</source>
        <translation>RMSE</translation>
    </message>
    <message>
        <source>MAE</source>
        <translation>MAE</translation>
    </message>
    <message>
        <source>R²</source>
        <translation>R²</translation>
    </message>
    <message>
        <source>Cosine</source>
        <translation>コサイン</translation>
    </message>
    <message>
        <source>Precision</source>
        <translation>適合率</translation>
    </message>
    <message>
        <source>Recall</source>
        <translation>再現率</translation>
    </message>
</context>
<context>
    <name>aubs::MetricsPanel</name>
    <message>
        <source>Paper: frames by index</source>
        <translation>論文: フレーム番号で対応付け</translation>
    </message>
    <message>
        <source>Time: on the clock, offsets applied</source>
        <translation>時間: 時計上で、オフセットを適用</translation>
    </message>
    <message>
        <source>Paper mode pairs frames by index and truncates to the shorter track, as the paper&apos;s code; time mode interpolates each prediction at the ground truth&apos;s times.</source>
        <translation>論文モードは論文のコードと同じくフレームを番号で対応付け、短い方のトラックに合わせて切り詰めます。時間モードは各予測を正解データの時刻で補間します。</translation>
    </message>
    <message>
        <source>only inside</source>
        <translation>内側のみ</translation>
    </message>
    <message>
        <source>everywhere except</source>
        <translation>以外のすべて</translation>
    </message>
    <message>
        <source>Score only where a tier (or one of its labels) holds, or everywhere except there.</source>
        <translation>階層（またはそのラベル）の区間だけ、またはそれ以外のすべてで評価します。</translation>
    </message>
    <message>
        <source>Mode:</source>
        <translation>モード:</translation>
    </message>
    <message>
        <source>Annotations:</source>
        <translation>アノテーション:</translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation>予測</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <source>The paper&apos;s recording-level metrics over all frames and shapes pooled.</source>
        <translation>全フレーム・全シェイプをまとめた論文の収録単位の指標。</translation>
    </message>
    <message>
        <source>Computing…</source>
        <translation>計算しています…</translation>
    </message>
    <message>
        <source>Scored outside %1.</source>
        <translation>%1 の外側で評価しました。</translation>
    </message>
    <message>
        <source>Scored inside %1.</source>
        <translation>%1 の内側で評価しました。</translation>
    </message>
    <message>
        <source>(none: the whole recording)</source>
        <translation>（なし: 収録全体）</translation>
    </message>
</context>
<context>
    <name>aubs::MicrophoneRecorder</name>
    <message>
        <source>cannot create the folder</source>
        <translation>フォルダーを作れません</translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation>書き込めません: %1</translation>
    </message>
    <message>
        <source>no microphone (no audio input device)</source>
        <translation>マイクがありません（音声入力デバイスがありません）</translation>
    </message>
    <message>
        <source>the microphone %1 records no 16-bit PCM</source>
        <translation>マイク %1 は 16 ビット PCM で録音できません</translation>
    </message>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1: 書き込めません: %2</translation>
    </message>
    <message>
        <source>the microphone %1 does not start (error %2)</source>
        <translation>マイク %1 が起動しません（エラー %2）</translation>
    </message>
    <message>
        <source>%1: cannot write: %2; audio stopped, the take goes on</source>
        <translation>%1: 書き込めません: %2。音声を止めました。テイクは続きます</translation>
    </message>
    <message>
        <source>the microphone failed (error %1): audio stopped, the take goes on</source>
        <translation>マイクが故障しました（エラー %1）: 音声を止めました。テイクは続きます</translation>
    </message>
</context>
<context>
    <name>aubs::ModelPanel</name>
    <message>
        <source>Baseline</source>
        <translation>ベースライン</translation>
    </message>
    <message>
        <source>The built-in FACS-to-ARKit linear mapping (needs no training)</source>
        <translation>組み込みの FACS から ARKit への線形写像（学習不要）</translation>
    </message>
    <message>
        <source>Load model…</source>
        <translation>モデルを読み込む…</translation>
    </message>
    <message>
        <source>A PyTorch checkpoint (.pth) of the paper&apos;s code or a .aubsmodel manifest</source>
        <translation>論文のコードの PyTorch チェックポイント（.pth）または .aubsmodel マニフェスト</translation>
    </message>
    <message>
        <source>Raw input (skip the moving average)</source>
        <translation>生の入力（移動平均を省く）</translation>
    </message>
    <message>
        <source>The paper&apos;s models were trained on a 6-frame moving average of the AU intensities</source>
        <translation>論文のモデルは AU 強度の 6 フレーム移動平均で学習されています</translation>
    </message>
    <message>
        <source>Predict current recording</source>
        <translation>現在の収録を予測</translation>
    </message>
    <message>
        <source>Predict folder…</source>
        <translation>フォルダーを予測…</translation>
    </message>
    <message>
        <source>Run the model on every OpenFace CSV of a folder and write _pred_&lt;key&gt;.csv files</source>
        <translation>フォルダー内のすべての OpenFace CSV でモデルを実行し、_pred_&lt;key&gt;.csv ファイルを書き出す</translation>
    </message>
    <message>
        <source>Model: &lt;b&gt;%1&lt;/b&gt; (%2)</source>
        <translation>モデル: &lt;b&gt;%1&lt;/b&gt;（%2）</translation>
    </message>
    <message>
        <source>Adds the prediction as a track of this recording</source>
        <translation>予測をこの収録のトラックとして追加します</translation>
    </message>
    <message>
        <source>The recording has no OpenFace AU track</source>
        <translation>この収録には OpenFace の AU トラックがありません</translation>
    </message>
    <message>
        <source>Load model</source>
        <translation>モデルの読み込み</translation>
    </message>
    <message>
        <source>Loaded %1</source>
        <translation>%1 を読み込みました</translation>
    </message>
    <message>
        <source>Models (*.pth *.aubsmodel *.json);;All files (*)</source>
        <translation>モデル (*.pth *.aubsmodel *.json);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>Predicting with %1…</source>
        <translation>%1 で予測しています…</translation>
    </message>
    <message>
        <source>%1: %2 frames in %3 ms (%4)</source>
        <translation>%1: %2 フレームを %3 ms で処理（%4）</translation>
    </message>
    <message>
        <source>Folder of OpenFace CSV files</source>
        <translation>OpenFace CSV ファイルのフォルダー</translation>
    </message>
    <message>
        <source>Folder for the predictions</source>
        <translation>予測の保存先フォルダー</translation>
    </message>
    <message>
        <source>Predict folder</source>
        <translation>フォルダーの予測</translation>
    </message>
    <message>
        <source>%1 holds no CSV file.</source>
        <translation>%1 には CSV ファイルがありません。</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>%1: %2 of %3 files (%4 frames) in %5 s, inference %6 s%7</source>
        <translation>%1: %3 個中 %2 個のファイル（%4 フレーム）を %5 秒で処理、推論 %6 秒%7</translation>
    </message>
    <message>
        <source>, cancelled</source>
        <translation>、キャンセルされました</translation>
    </message>
    <message>
        <source>%1 files failed:
%2</source>
        <translation>%1 個のファイルが失敗しました:
%2</translation>
    </message>
</context>
<context>
    <name>aubs::Project</name>
    <message>
        <source>missing file</source>
        <translation>ファイルがありません</translation>
    </message>
    <message>
        <source>re-timed to %1 Hz</source>
        <translation>%1 Hz に時刻を付け直しました</translation>
    </message>
    <message>
        <source>not a format the studio reads (OpenFace or Live Link Face CSV, blend-shape CSV, .npy, MediaPipe, Audio2Face JSON or a video)</source>
        <translation>このスタジオで読めない形式です（OpenFace・Live Link Face の CSV、ブレンドシェイプ CSV、.npy、MediaPipe、Audio2Face JSON、動画のいずれかが必要です）</translation>
    </message>
    <message>
        <source>not an aubs project: expected &quot;format&quot;: &quot;aubs-project&quot;</source>
        <translation>aubs のプロジェクトではありません: &quot;format&quot;: &quot;aubs-project&quot; が必要です</translation>
    </message>
    <message>
        <source>project schema version %1 is not supported (this studio reads 1 to %2)</source>
        <translation>プロジェクトのスキーマ版 %1 には対応していません（このスタジオが読めるのは 1 から %2 まで）</translation>
    </message>
    <message>
        <source>&quot;tracks&quot; must be an array</source>
        <translation>&quot;tracks&quot; は配列でなければなりません</translation>
    </message>
    <message>
        <source>track %1: expected an object</source>
        <translation>トラック %1: オブジェクトが必要です</translation>
    </message>
    <message>
        <source>track %1: &quot;path&quot; is missing</source>
        <translation>トラック %1: &quot;path&quot; がありません</translation>
    </message>
    <message>
        <source>file not found</source>
        <translation>ファイルが見つかりません</translation>
    </message>
    <message>
        <source>invalid JSON at byte %1: %2</source>
        <translation>%1 バイト目の JSON が不正です: %2</translation>
    </message>
    <message>
        <source>not an aubs project: expected a JSON object</source>
        <translation>aubs のプロジェクトではありません: JSON オブジェクトが必要です</translation>
    </message>
</context>
<context>
    <name>aubs::RecordingEvaluation</name>
    <message>
        <source>No ground-truth track: add one (or set a track&apos;s role to ground truth).</source>
        <translation>正解データのトラックがありません: 追加するか、トラックの役割を正解データにしてください。</translation>
    </message>
    <message>
        <source>No prediction track to compare with the ground truth.</source>
        <translation>正解データと比べる予測のトラックがありません。</translation>
    </message>
    <message>
        <source>The annotation selection (%1) leaves no time to score.</source>
        <translation>選択したアノテーション（%1）では評価できる時間が残りません。</translation>
    </message>
</context>
<context>
    <name>aubs::RecoveryStore</name>
    <message>
        <source>not a readable recovery file (%1)</source>
        <translation>読み取れない復元ファイルです（%1）</translation>
    </message>
    <message>
        <source>cannot create the recovery folder</source>
        <translation>復元用フォルダーを作成できません</translation>
    </message>
    <message>
        <source>cannot take the recovery lock</source>
        <translation>復元用のロックを取得できません</translation>
    </message>
</context>
<context>
    <name>aubs::Roles</name>
    <message>
        <source>AU input</source>
        <translation>AU 入力</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>正解データ</translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation>予測</translation>
    </message>
    <message>
        <source>Video</source>
        <translation>動画</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>その他</translation>
    </message>
</context>
<context>
    <name>aubs::Session</name>
    <message>
        <source>Change offset</source>
        <translation>オフセットの変更</translation>
    </message>
    <message>
        <source>There is no track %1 (the recording has %2).</source>
        <translation>トラック %1 はありません（この録画のトラック数は %2）。</translation>
    </message>
    <message>
        <source>The track &quot;%1&quot; has neither data nor a video.</source>
        <translation>トラック「%1」にはデータも動画もありません。</translation>
    </message>
    <message>
        <source>Add track &quot;%1&quot;</source>
        <translation>トラック「%1」の追加</translation>
    </message>
    <message>
        <source>Remove track &quot;%1&quot;</source>
        <translation>トラック「%1」の削除</translation>
    </message>
    <message>
        <source>An offset must be a finite number of seconds.</source>
        <translation>オフセットは有限の秒数でなければなりません。</translation>
    </message>
    <message>
        <source>A track name cannot be empty.</source>
        <translation>トラック名は空にできません。</translation>
    </message>
    <message>
        <source>Rename track to &quot;%1&quot;</source>
        <translation>トラック名を「%1」に変更</translation>
    </message>
    <message>
        <source>Only a video can have the video role.</source>
        <translation>動画の役割を持てるのは動画だけです。</translation>
    </message>
    <message>
        <source>Change role of &quot;%1&quot;</source>
        <translation>「%1」の役割の変更</translation>
    </message>
    <message>
        <source>&quot;%1&quot; has no samples to re-time.</source>
        <translation>「%1」には時刻を付け直すサンプルがありません。</translation>
    </message>
    <message>
        <source>A rate must be between 0 and 1000 Hz (got %1).</source>
        <translation>レートは 0 から 1000 Hz の間でなければなりません（指定値 %1）。</translation>
    </message>
    <message>
        <source>Set rate of &quot;%1&quot; to %2 Hz</source>
        <translation>「%1」のレートを %2 Hz に設定</translation>
    </message>
    <message>
        <source>The replacement has neither data nor a video.</source>
        <translation>置き換え先にはデータも動画もありません。</translation>
    </message>
    <message>
        <source>Replace data of &quot;%1&quot;</source>
        <translation>「%1」のデータの置き換え</translation>
    </message>
</context>
<context>
    <name>aubs::ShapeMetricsModel</name>
    <message>
        <source>Blend shape</source>
        <translation>ブレンドシェイプ</translation>
    </message>
    <message>
        <source>Prediction</source>
        <translation>予測</translation>
    </message>
    <message>
        <source>Pearson r</source>
        <translation>ピアソン r</translation>
    </message>
</context>
<context>
    <name>aubs::SpanReadout</name>
    <message>
        <source>curve</source>
        <translation>カーブ</translation>
    </message>
    <message>
        <source>track</source>
        <translation>トラック</translation>
    </message>
    <message>
        <source>Metrics of the span A–B (time mode)</source>
        <translation>区間 A–B の指標（時刻モード）</translation>
    </message>
    <message>
        <source>prediction</source>
        <translation>予測</translation>
    </message>
    <message>
        <source>shape</source>
        <translation>シェイプ</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <source>pooled</source>
        <translation>全体</translation>
    </message>
</context>
<context>
    <name>aubs::TimelineView</name>
    <message>
        <source>Drag to scrub. Shift+drag on the ruler: loop range. Ctrl+drag a track: shift it in time. Right-click a track for its offset, rate and file.</source>
        <translation>ドラッグで再生位置を移動。ルーラー上で Shift+ドラッグ: ループ範囲。トラックを Ctrl+ドラッグ: 時間をずらす。右クリックでオフセット・レート・ファイルを設定。</translation>
    </message>
    <message>
        <source>Drop face videos, OpenFace or Live Link Face files here</source>
        <translation>顔の動画、OpenFace や Live Link Face のファイルをここにドロップ</translation>
    </message>
    <message>
        <source>%1 (missing)</source>
        <translation>%1（見つかりません）</translation>
    </message>
    <message>
        <source>%1%2 s</source>
        <translation>%1%2 秒</translation>
    </message>
    <message>
        <source>Locate file…</source>
        <translation>ファイルの場所を指定…</translation>
    </message>
    <message>
        <source>Set offset…</source>
        <translation>オフセットを設定…</translation>
    </message>
    <message>
        <source>Set rate…</source>
        <translation>レートを設定…</translation>
    </message>
    <message>
        <source>Rename…</source>
        <translation>名前を変更…</translation>
    </message>
    <message>
        <source>Replace file…</source>
        <translation>ファイルを置き換え…</translation>
    </message>
    <message>
        <source>Remove track</source>
        <translation>トラックを削除</translation>
    </message>
    <message>
        <source>Cannot change the track</source>
        <translation>トラックを変更できません</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>オフセット</translation>
    </message>
    <message>
        <source>Offset of &quot;%1&quot; on the clock (seconds; positive: later):</source>
        <translation>時計上での「%1」のオフセット（秒、正の値で後ろへ）:</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>レート</translation>
    </message>
    <message>
        <source>Sample rate of &quot;%1&quot; (Hz); samples are re-timed to i / rate:</source>
        <translation>「%1」のサンプルレート（Hz）。サンプルの時刻は i / レート に付け直されます:</translation>
    </message>
    <message>
        <source>Rename track</source>
        <translation>トラック名の変更</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>名前:</translation>
    </message>
    <message>
        <source>Locate &quot;%1&quot;</source>
        <translation>「%1」の場所を指定</translation>
    </message>
</context>
<context>
    <name>aubs::TimelineWidget</name>
    <message>
        <source>%1 s · frame %2 (%3 fps)</source>
        <translation>%1 秒 · フレーム %2（%3 fps）</translation>
    </message>
    <message>
        <source>Go to start (Home)</source>
        <translation>先頭へ（Home）</translation>
    </message>
    <message>
        <source>One frame back (Left)</source>
        <translation>1 フレーム戻る（←）</translation>
    </message>
    <message>
        <source>Play / pause (Space)</source>
        <translation>再生 / 一時停止（Space）</translation>
    </message>
    <message>
        <source>One frame forward (Right)</source>
        <translation>1 フレーム進む（→）</translation>
    </message>
    <message>
        <source>Go to end (End)</source>
        <translation>末尾へ（End）</translation>
    </message>
    <message>
        <source>Loop the range selected with Shift+drag on the ruler (click again to clear)</source>
        <translation>ルーラー上で Shift+ドラッグして選んだ範囲をループ（もう一度クリックで解除）</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>再生速度</translation>
    </message>
    <message>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
</context>
<context>
    <name>aubs::TrainingPanel</name>
    <message>
        <source>Start</source>
        <translation>開始</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>一時停止</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>corrected pairs (aubs lag --export-aligned DIR)</source>
        <translation>補正済みペア（aubs lag --export-aligned DIR）</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>参照…</translation>
    </message>
    <message>
        <source>Folder of corrected pairs</source>
        <translation>補正済みペアのフォルダー</translation>
    </message>
    <message>
        <source>the paper&apos;s (random_split, seed 42)</source>
        <translation>論文の分割（random_split、シード 42）</translation>
    </message>
    <message>
        <source>by participant</source>
        <translation>参加者ごと</translation>
    </message>
    <message>
        <source>custom</source>
        <translation>カスタム</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>データ</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>分割</translation>
    </message>
    <message>
        <source>Preset (Table 1)</source>
        <translation>プリセット（表 1）</translation>
    </message>
    <message>
        <source>hidden</source>
        <translation>隠れ層</translation>
    </message>
    <message>
        <source>batch</source>
        <translation>バッチ</translation>
    </message>
    <message>
        <source>patience</source>
        <translation>patience</translation>
    </message>
    <message>
        <source>epochs</source>
        <translation>エポック数</translation>
    </message>
    <message>
        <source>Network</source>
        <translation>ネットワーク</translation>
    </message>
    <message>
        <source>loss</source>
        <translation>損失</translation>
    </message>
    <message>
        <source>lr</source>
        <translation>学習率</translation>
    </message>
    <message>
        <source>scheduler</source>
        <translation>スケジューラー</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>学習</translation>
    </message>
    <message>
        <source>MODEL.pth</source>
        <translation>MODEL.pth</translation>
    </message>
    <message>
        <source>Output</source>
        <translation>出力</translation>
    </message>
    <message>
        <source>epoch</source>
        <translation>エポック</translation>
    </message>
    <message>
        <source>loss (summed over a batch)</source>
        <translation>損失（バッチ内の合計）</translation>
    </message>
    <message>
        <source>train</source>
        <translation>学習</translation>
    </message>
    <message>
        <source>validation</source>
        <translation>検証</translation>
    </message>
    <message>
        <source>per batch (smoothed)</source>
        <translation>バッチごと（平滑化）</translation>
    </message>
    <message>
        <source>best epoch</source>
        <translation>最良のエポック</translation>
    </message>
    <message>
        <source>A training is running.</source>
        <translation>学習を実行中です。</translation>
    </message>
    <message>
        <source>Choose the data folder and the output first.</source>
        <translation>先にデータのフォルダーと出力を選んでください。</translation>
    </message>
    <message>
        <source>Reading the data…</source>
        <translation>データを読み込んでいます…</translation>
    </message>
    <message>
        <source>Cancelled; the last finished epoch is kept in %1.</source>
        <translation>キャンセルしました。最後に終わったエポックは %1 に残してあります。</translation>
    </message>
    <message>
        <source>Done: epoch %1 kept; test (%2 recordings) R² %3, RMSE %4, precision %5, recall %6. Wrote %7.</source>
        <translation>完了: エポック %1 を採用。テスト（%2 収録）R² %3、RMSE %4、適合率 %5、再現率 %6。%7 を書き出しました。</translation>
    </message>
    <message>
        <source>Cancelled while reading the data.</source>
        <translation>データの読み込み中にキャンセルしました。</translation>
    </message>
    <message>
        <source>Paused (between batches).</source>
        <translation>一時停止中（バッチの間）。</translation>
    </message>
    <message>
        <source>Training…</source>
        <translation>学習中…</translation>
    </message>
    <message>
        <source>Epoch %1 of at most %2: train %3, validation %4, best epoch %5; at most %6 s left (early stopping may end sooner).</source>
        <translation>エポック %1 / 最大 %2: 学習 %3、検証 %4、最良のエポック %5。残り最大 %6 秒（早期終了でもっと早く終わることがあります）。</translation>
    </message>
</context>
<context>
    <name>aubs::VideoOutput</name>
    <message>
        <source>no video encoder (avc1, mp4v, MJPG) could open the file for writing</source>
        <translation>書き込み用にファイルを開けるビデオエンコーダー（avc1、mp4v、MJPG）がありません</translation>
    </message>
    <message>
        <source>cannot write: the finished video holds %1 of the %2 frames written (the disk may be full)</source>
        <translation>書き込めません: 完成したビデオには書き込んだ %2 フレームのうち %1 フレームしかありません（ディスクがいっぱいかもしれません）</translation>
    </message>
</context>
<context>
    <name>aubs::VideoWidget</name>
    <message>
        <source>No video: drop an mp4, mkv, avi, wmv or mov file here</source>
        <translation>動画なし: mp4・mkv・avi・wmv・mov ファイルをここにドロップ</translation>
    </message>
    <message>
        <source>The video starts in %1 s</source>
        <translation>動画はあと %1 秒で始まります</translation>
    </message>
    <message>
        <source>The video has ended</source>
        <translation>動画は終わりました</translation>
    </message>
    <message>
        <source>frame %1 / %2 · %3 s</source>
        <translation>フレーム %1 / %2 · %3 秒</translation>
    </message>
    <message>
        <source>≈ frame %1 / %2 · %3 s, decoding the exact frame</source>
        <translation>≈ フレーム %1 / %2 · %3 秒（正確なフレームをデコード中）</translation>
    </message>
</context>
<context>
    <name>aubs::VocabularyEditor</name>
    <message>
        <source>Vocabulary of %1</source>
        <translation>%1 の語彙</translation>
    </message>
    <message>
        <source>Vocabulary &quot;%1&quot;. Labels still used by annotations must stay.</source>
        <translation>語彙「%1」。アノテーションで使われているラベルは削除できません。</translation>
    </message>
    <message>
        <source>Vocabulary &quot;%1&quot;, shared with %2: they change too. Labels still used by annotations must stay.</source>
        <translation>語彙「%1」は %2 と共有されています（それらも変わります）。アノテーションで使われているラベルは削除できません。</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>ラベル</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>キー</translation>
    </message>
    <message>
        <source>Colour (#rrggbb)</source>
        <translation>色（#rrggbb）</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>説明</translation>
    </message>
    <message>
        <source>Add entry</source>
        <translation>項目を追加</translation>
    </message>
    <message>
        <source>Remove selected</source>
        <translation>選択を削除</translation>
    </message>
    <message>
        <source>A vocabulary needs at least one entry.</source>
        <translation>語彙には少なくとも 1 つの項目が必要です。</translation>
    </message>
    <message>
        <source>Row %1 has no label.</source>
        <translation>%1 行目にラベルがありません。</translation>
    </message>
    <message>
        <source>Row %1: the label &quot;%2&quot; is there twice.</source>
        <translation>%1 行目：ラベル「%2」が重複しています。</translation>
    </message>
    <message>
        <source>Row %1: a key is one letter or digit, not &quot;%2&quot;.</source>
        <translation>%1 行目：キーは 1 文字の英字か数字です（「%2」は不可）。</translation>
    </message>
    <message>
        <source>Row %1: the key &quot;%2&quot; is already taken.</source>
        <translation>%1 行目：キー「%2」はすでに使われています。</translation>
    </message>
    <message>
        <source>Row %1: the colour &quot;%2&quot; is not #rrggbb.</source>
        <translation>%1 行目：色「%2」は #rrggbb 形式ではありません。</translation>
    </message>
</context>
<context>
    <name>aubs::VtkGlWidget</name>
    <message>
        <source>The %1 platform cannot show OpenGL widgets: the avatar is not drawn here.</source>
        <translation>%1 プラットフォームでは OpenGL ウィジェットを表示できません: ここにはアバターを描画しません。</translation>
    </message>
    <message>
        <source>OpenGL is not available here (platform %1): the avatar cannot be drawn.</source>
        <translation>この環境では OpenGL を使えません（プラットフォーム %1）: アバターを描画できません。</translation>
    </message>
    <message>
        <source>OpenGL %1.%2 is too old for the avatar view (3.2 is needed).</source>
        <translation>OpenGL %1.%2 はアバター表示には古すぎます（3.2 が必要です）。</translation>
    </message>
    <message>
        <source>OpenGL is not available here: the avatar cannot be drawn.</source>
        <translation>この環境では OpenGL を使えません: アバターを描画できません。</translation>
    </message>
</context>
<context>
    <name>aubs::align</name>
    <message>
        <source>no column &apos;%1&apos;; expected the lag table of `aubs lag --out` (max_lag, delay_ms, max_corr, ...)</source>
        <translation>列 &apos;%1&apos; がありません。`aubs lag --out` のラグ表（max_lag、delay_ms、max_corr、...）が必要です</translation>
    </message>
    <message>
        <source>expected a number in column &apos;%1&apos;</source>
        <translation>列 &apos;%1&apos; には数値が必要です</translation>
    </message>
</context>
<context>
    <name>aubs::annotation::AnnotationDocument</name>
    <message>
        <source>Annotation times must be finite numbers.</source>
        <translation>アノテーションの時刻は有限の数値でなければなりません。</translation>
    </message>
    <message>
        <source>An annotation cannot end (%1 s) before it starts (%2 s).</source>
        <translation>アノテーションの終了（%1 秒）を開始（%2 秒）より前にはできません。</translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; holds points: start and end must be equal.</source>
        <translation>ティア「%1」はポイントのティアです: 開始と終了は同じでなければなりません。</translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; holds intervals: an annotation needs a duration.</source>
        <translation>ティア「%1」は区間のティアです: アノテーションには長さが必要です。</translation>
    </message>
    <message>
        <source>An apex must lie between onset and offset of a FACS event.</source>
        <translation>アペックスは FACS イベントのオンセットとオフセットの間になければなりません。</translation>
    </message>
    <message>
        <source>Intensity is one of FACS&apos;s letters A-E, on FACS tiers only.</source>
        <translation>強度は FACS の A～E のいずれかの文字で、FACS ティアでのみ指定できます。</translation>
    </message>
    <message>
        <source>An annotation&apos;s value must be a finite number.</source>
        <translation>アノテーションの値は有限の数値でなければなりません。</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not in the vocabulary &apos;%2&apos; of tier &apos;%3&apos;.</source>
        <translation>「%1」はティア「%3」の語彙「%2」にありません。</translation>
    </message>
    <message>
        <source>A tier needs a name.</source>
        <translation>ティアには名前が必要です。</translation>
    </message>
    <message>
        <source>A tier named &apos;%1&apos; exists already.</source>
        <translation>「%1」という名前のティアはすでにあります。</translation>
    </message>
    <message>
        <source>There is no vocabulary &apos;%1&apos;.</source>
        <translation>語彙「%1」はありません。</translation>
    </message>
    <message>
        <source>Add tier %1</source>
        <translation>ティア %1 の追加</translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; depends on &apos;%2&apos;: remove it first.</source>
        <translation>ティア「%1」は「%2」に依存しています: 先にそのティアを削除してください。</translation>
    </message>
    <message>
        <source>Remove tier %1</source>
        <translation>ティア %1 の削除</translation>
    </message>
    <message>
        <source>Rename tier %1 to %2</source>
        <translation>ティア名を %1 から %2 に変更</translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; uses &apos;%2&apos;, which vocabulary &apos;%3&apos; lacks.</source>
        <translation>ティア「%1」は「%2」を使っていますが、語彙「%3」にはありません。</translation>
    </message>
    <message>
        <source>Set vocabulary of %1</source>
        <translation>%1 の語彙の設定</translation>
    </message>
    <message>
        <source>A vocabulary needs an id.</source>
        <translation>語彙には ID が必要です。</translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; uses &apos;%2&apos;: the vocabulary must keep it.</source>
        <translation>ティア「%1」は「%2」を使っています: 語彙から外せません。</translation>
    </message>
    <message>
        <source>Edit vocabulary %1</source>
        <translation>語彙 %1 の編集</translation>
    </message>
    <message>
        <source>Add annotation %1</source>
        <translation>アノテーション %1 の追加</translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; has no annotation %2.</source>
        <translation>ティア「%1」にはアノテーション %2 がありません。</translation>
    </message>
    <message>
        <source>Remove annotation %1</source>
        <translation>アノテーション %1 の削除</translation>
    </message>
    <message>
        <source>Edit annotation %1</source>
        <translation>アノテーション %1 の編集</translation>
    </message>
    <message>
        <source>Tier names must be unique and not empty (&apos;%1&apos;).</source>
        <translation>ティア名は重複せず、空でない必要があります（「%1」）。</translation>
    </message>
    <message>
        <source>Tier &apos;%1&apos; refers to a missing vocabulary &apos;%2&apos;.</source>
        <translation>ティア「%1」は存在しない語彙「%2」を参照しています。</translation>
    </message>
    <message>
        <source>Replace annotations</source>
        <translation>アノテーションの置き換え</translation>
    </message>
    <message>
        <source>There is no tier named &apos;%1&apos;.</source>
        <translation>&apos;%1&apos; という名前のティアはありません。</translation>
    </message>
</context>
<context>
    <name>aubs::annotation::Eaf</name>
    <message>
        <source>expected an XML document</source>
        <translation>XML 文書が必要です</translation>
    </message>
    <message>
        <source>expected ANNOTATION_DOCUMENT as the root element, found %1</source>
        <translation>ルート要素は ANNOTATION_DOCUMENT である必要がありますが、%1 でした</translation>
    </message>
    <message>
        <source>%1 needs the attribute %2</source>
        <translation>%1 には属性 %2 が必要です</translation>
    </message>
    <message>
        <source>Element %1 is not part of EAF 3.0; it was kept as it is.</source>
        <translation>要素 %1 は EAF 3.0 にありません。そのまま保持しました。</translation>
    </message>
    <message>
        <source>TIME_UNITS must be milliseconds, PAL-frames or NTSC-frames, not &apos;%1&apos;</source>
        <translation>TIME_UNITS は milliseconds、PAL-frames、NTSC-frames のいずれかで、&apos;%1&apos; ではいけません</translation>
    </message>
    <message>
        <source>Times were given in %1; the studio writes milliseconds.</source>
        <translation>時刻は %1 で与えられていました。スタジオはミリ秒で書き出します。</translation>
    </message>
    <message>
        <source>%1 must be a whole number, not &apos;%2&apos;</source>
        <translation>%1 は整数である必要があり、&apos;%2&apos; ではいけません</translation>
    </message>
    <message>
        <source>TIME_ORDER holds TIME_SLOT elements only, not %1</source>
        <translation>TIME_ORDER が持てるのは TIME_SLOT 要素だけで、%1 は持てません</translation>
    </message>
    <message>
        <source>time slot %1 is defined twice</source>
        <translation>タイムスロット %1 が 2 回定義されています</translation>
    </message>
    <message>
        <source>TIER holds ANNOTATION elements only, not %1</source>
        <translation>TIER が持てるのは ANNOTATION 要素だけで、%1 は持てません</translation>
    </message>
    <message>
        <source>expected ALIGNABLE_ANNOTATION or REF_ANNOTATION, found %1</source>
        <translation>ALIGNABLE_ANNOTATION か REF_ANNOTATION が必要ですが、%1 でした</translation>
    </message>
    <message>
        <source>The %1 attribute of single annotations is not kept.</source>
        <translation>個々のアノテーションの %1 属性は保持されません。</translation>
    </message>
    <message>
        <source>The EXT_REF of controlled vocabularies is not kept.</source>
        <translation>統制語彙の EXT_REF は保持されません。</translation>
    </message>
    <message>
        <source>Vocabulary %1 has values in several languages; only %2 is kept.</source>
        <translation>語彙 %1 は複数の言語の値を持っています。%2 だけを保持します。</translation>
    </message>
    <message>
        <source>%1 time slots had no time value; they were placed evenly between their aligned neighbours and are written back aligned.</source>
        <translation>%1 個のタイムスロットに時刻がありませんでした。時刻のある前後のスロットの間に均等に配置し、時刻付きで書き戻します。</translation>
    </message>
    <message>
        <source>annotation id %1 is used twice</source>
        <translation>アノテーション ID %1 が 2 回使われています</translation>
    </message>
    <message>
        <source>the PREVIOUS_ANNOTATION chain of annotation %1 is broken</source>
        <translation>アノテーション %1 の PREVIOUS_ANNOTATION の連鎖が途切れています</translation>
    </message>
    <message>
        <source>annotation %1 refers to an unknown time slot %2</source>
        <translation>アノテーション %1 が不明なタイムスロット %2 を参照しています</translation>
    </message>
    <message>
        <source>annotation %1 ends before it starts</source>
        <translation>アノテーション %1 が始まる前に終わっています</translation>
    </message>
    <message>
        <source>annotation %1 refers to an unknown annotation %2</source>
        <translation>アノテーション %1 が不明なアノテーション %2 を参照しています</translation>
    </message>
    <message>
        <source>annotation %1 refers to itself through its parents</source>
        <translation>アノテーション %1 が親をたどって自分自身を参照しています</translation>
    </message>
    <message>
        <source>annotation %1 on tier %2 must hold a number, not &apos;%3&apos;</source>
        <translation>ティア %2 のアノテーション %1 は数値である必要があり、&apos;%3&apos; ではいけません</translation>
    </message>
    <message>
        <source>tier %1 refers to an unknown linguistic type %2</source>
        <translation>ティア %1 が不明な言語タイプ %2 を参照しています</translation>
    </message>
    <message>
        <source>linguistic type %1 refers to an unknown vocabulary %2</source>
        <translation>言語タイプ %1 が不明な語彙 %2 を参照しています</translation>
    </message>
    <message>
        <source>tier id %1 is used twice</source>
        <translation>ティア ID %1 が 2 回使われています</translation>
    </message>
    <message>
        <source>EAF stores whole milliseconds: finer times were rounded.</source>
        <translation>EAF はミリ秒単位の整数で保存します: より細かい時刻は丸めました。</translation>
    </message>
    <message>
        <source>tier &apos;%1&apos; is bound to vocabulary &apos;%2&apos;, which the annotations do not hold: written without it</source>
        <translation>ティア &apos;%1&apos; は語彙 &apos;%2&apos; に結び付いていますが、アノテーションにその語彙がありません: 語彙なしで書き出しました</translation>
    </message>
    <message>
        <source>Annotations of symbolic tier %1 outside any annotation of %2 were left out.</source>
        <translation>シンボリックティア %1 のアノテーションのうち、%2 のどのアノテーションにも含まれないものは除外しました。</translation>
    </message>
    <message>
        <source>TIME_VALUE %1 is outside 0 to %2 time units (7 days)</source>
        <translation>TIME_VALUE %1 が 0〜%2 時間単位（7 日）の範囲外です</translation>
    </message>
</context>
<context>
    <name>aubs::cli::Commands</name>
    <message>
        <source>agreement per AU: a FACS coding vs OpenFace, or two coders (kappa, F1, onset/offset)</source>
        <translation>AU ごとの一致度: FACS のコーディングと OpenFace、または 2 人のコーダー（カッパ、F1、開始・終了）</translation>
    </message>
    <message>
        <source>automatic annotation tiers to .eaf, .eaf to ELAN-style TSV/CSV, .eaf summary</source>
        <translation>自動のアノテーションティアを .eaf へ、.eaf を ELAN 形式の TSV/CSV へ、.eaf の概要</translation>
    </message>
    <message>
        <source>per-frame SSIM/PSNR and difference boxes of two videos</source>
        <translation>2 本の動画のフレームごとの SSIM/PSNR と差分の枠</translation>
    </message>
    <message>
        <source>write a blend-shape track as Live Link Face or the paper&apos;s CSV</source>
        <translation>ブレンドシェイプのトラックを Live Link Face または論文の CSV として書き出します</translation>
    </message>
    <message>
        <source>predict blend shapes from OpenFace AUs (GRU checkpoint, manifest or baseline)</source>
        <translation>OpenFace の AU からブレンドシェイプを予測します（GRU チェックポイント、マニフェスト、ベースライン）</translation>
    </message>
    <message>
        <source>what a file is and holds: format, channels, samples, rate, duration</source>
        <translation>ファイルが何で何を含むか: 形式、チャンネル、サンプル、レート、長さ</translation>
    </message>
    <message>
        <source>lag between OpenFace AUs and ARKit blend shapes (the paper&apos;s method and better ones)</source>
        <translation>OpenFace の AU と ARKit ブレンドシェイプのラグ（論文の方法とより良い方法）</translation>
    </message>
    <message>
        <source>combine shard outputs of `aubs metrics --shard` into one result</source>
        <translation>`aubs metrics --shard` のシャードの出力を 1 つの結果にまとめます</translation>
    </message>
    <message>
        <source>the paper&apos;s metrics (RMSE, R2, precision, recall) of predictions vs ground truth</source>
        <translation>予測と正解データの論文の指標（RMSE、R2、適合率、再現率）</translation>
    </message>
    <message>
        <source>render the avatar offscreen from a track or weights (PNG, folder, video)</source>
        <translation>トラックまたは重みからアバターをオフスクリーンで描画します（PNG、フォルダー、動画）</translation>
    </message>
    <message>
        <source>comparison report (HTML + PDF) with plots, tables and provenance</source>
        <translation>グラフ、表、来歴付きの比較レポート（HTML + PDF）</translation>
    </message>
    <message>
        <source>render the avatar offscreen (not built in: headless build)</source>
        <translation>アバターをオフスクリーンで描画します（組み込まれていません: ヘッドレスビルド）</translation>
    </message>
    <message>
        <source>speech loudness (RMS, EBU R128) and voice activity of a video&apos;s audio; decoded WAV</source>
        <translation>ビデオの音声の発話ラウドネス（RMS、EBU R128）と音声区間。デコードした WAV</translation>
    </message>
    <message>
        <source>Live Link Face stream: replay a capture, record a take</source>
        <translation>Live Link Face のストリーム: キャプチャを再送し、テイクを記録</translation>
    </message>
    <message>
        <source>the paper&apos;s train/validation/test split of a data set (PyTorch&apos;s, exactly)</source>
        <translation>データセットの論文どおりの学習・検証・テスト分割（PyTorch と完全に同じ）</translation>
    </message>
    <message>
        <source>train the paper&apos;s GRUNetPack (PyTorch-exact) and evaluate it on the test split</source>
        <translation>論文の GRUNetPack を学習し（PyTorch と同じ結果）、テスト分割で評価</translation>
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
        <translation>使い方: aubs &lt;コマンド&gt; [オプション]

aubs-studio のコマンドライン: 顔のアクションユニットと ARKit ブレンドシェイプの
データを調べ、変換し、位置合わせし、評価します。

コマンド:
</translation>
    </message>
    <message>
        <source>
`aubs &lt;command&gt; --help` describes each command.
Exit codes: 0 success, 1 internal failure, 2 bad input or usage.
</source>
        <translation>
`aubs &lt;コマンド&gt; --help` で各コマンドの説明を表示します。
終了コード: 0 成功、1 内部エラー、2 不正な入力または使い方。
</translation>
    </message>
    <message>
        <source>aubs: unknown command &apos;%1&apos; (see aubs --help)</source>
        <translation>aubs: 不明なコマンド &apos;%1&apos; です（aubs --help を参照）</translation>
    </message>
</context>
<context>
    <name>aubs::cli::Support</name>
    <message>
        <source>--shard expects K/N with 1 &lt;= K &lt;= N &lt;= 100000, got &apos;%1&apos;</source>
        <translation>--shard には 1 &lt;= K &lt;= N &lt;= 100000 の K/N が必要ですが、&apos;%1&apos; でした</translation>
    </message>
    <message>
        <source>%1: expected a number in %2, got %3</source>
        <translation>%1: %2 の範囲の数が必要ですが、%3 でした</translation>
    </message>
</context>
<context>
    <name>aubs::cli::agree</name>
    <message>
        <source>no tier named &apos;%1&apos; (the file has: %2)</source>
        <translation>&apos;%1&apos; という名前のティアがありません（ファイルにあるもの: %2）</translation>
    </message>
    <message>
        <source>reference: %1   other: %2   frames: %3</source>
        <translation>基準: %1   比較: %2   フレーム: %3</translation>
    </message>
    <message>
        <source> (%1 skipped: tracking failed)</source>
        <translation>（%1 はトラッキング失敗のため除外）</translation>
    </message>
    <message>
        <source>label</source>
        <translation>ラベル</translation>
    </message>
    <message>
        <source>name</source>
        <translation>名前</translation>
    </message>
    <message>
        <source>kappa</source>
        <translation>カッパ</translation>
    </message>
    <message>
        <source>prec</source>
        <translation>適合率</translation>
    </message>
    <message>
        <source>recall</source>
        <translation>再現率</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>events</source>
        <translation>イベント</translation>
    </message>
    <message>
        <source>matched</source>
        <translation>一致</translation>
    </message>
    <message>
        <source>|onset| s</source>
        <translation>|オンセット| s</translation>
    </message>
    <message>
        <source>|offset| s</source>
        <translation>|オフセット| s</translation>
    </message>
    <message>
        <source>ELAN file holding the reference coding.</source>
        <translation>基準のコーディングを持つ ELAN ファイル。</translation>
    </message>
    <message>
        <source>The reference tier (FACS labels such as AU12, 12 or 12C).</source>
        <translation>基準のティア（AU12、12、12C などの FACS ラベル）。</translation>
    </message>
    <message>
        <source>Compare with this OpenFace CSV (AUxx_c presence by default).</source>
        <translation>この OpenFace CSV と比較します（既定では AUxx_c の有無）。</translation>
    </message>
    <message>
        <source>With --openface: present where AUxx_r &gt;= X instead of AUxx_c.</source>
        <translation>--openface と併用: AUxx_c の代わりに AUxx_r &gt;= X を出現とみなします。</translation>
    </message>
    <message>
        <source>Compare with a second coder&apos;s tier in this ELAN file (default: --eaf).</source>
        <translation>この ELAN ファイルにある 2 人目のコーダーのティアと比較します（既定: --eaf）。</translation>
    </message>
    <message>
        <source>The second coder&apos;s tier.</source>
        <translation>2 人目のコーダーのティア。</translation>
    </message>
    <message>
        <source>Frames per second: the frame grid for two coders (default 30); with --openface, overrides the CSV&apos;s rate.</source>
        <translation>毎秒のフレーム数: 2 人のコーダーを比べるフレームの格子（既定 30）。--openface では CSV のレートを上書きします。</translation>
    </message>
    <message>
        <source>Print a JSON object instead of the table.</source>
        <translation>表の代わりに JSON オブジェクトを出力します。</translation>
    </message>
    <message>
        <source>Agreement per action unit (or label): frame-wise Cohen&apos;s kappa, precision, recall and F1 with the first tier as reference, and event-level onset/offset errors of events matched by overlap. Either a coding tier against OpenFace (--openface), or two coders&apos; tiers (--tier2, optionally in --eaf2). See docs/annotation.md.</source>
        <translation>アクションユニット（またはラベル）ごとの一致度: 最初のティアを基準としたフレーム単位の Cohen のカッパ、適合率、再現率、F1、および重なりで対応付けたイベントの開始・終了の誤差。コーディングのティアと OpenFace（--openface）、または 2 人のコーダーのティア（--tier2、必要なら --eaf2 の中）を比べます。docs/annotation.md を参照。</translation>
    </message>
    <message>
        <source>--eaf and --tier are required</source>
        <translation>--eaf と --tier が必要です</translation>
    </message>
    <message>
        <source>give either --openface or --tier2</source>
        <translation>--openface か --tier2 のどちらかを指定してください</translation>
    </message>
    <message>
        <source>--threshold applies to --openface only</source>
        <translation>--threshold は --openface にだけ使えます</translation>
    </message>
</context>
<context>
    <name>aubs::cli::annotate</name>
    <message>
        <source>auto needs --out FILE.eaf</source>
        <translation>auto には --out FILE.eaf が必要です</translation>
    </message>
    <message>
        <source>--prediction and --ground-truth go together</source>
        <translation>--prediction と --ground-truth は一緒に指定します</translation>
    </message>
    <message>
        <source>give --openface, --tracking, or --prediction with --ground-truth</source>
        <translation>--openface、--tracking、または --prediction と --ground-truth を指定してください</translation>
    </message>
    <message>
        <source>OpenFace tracking lost</source>
        <translation>OpenFace のトラッキング喪失</translation>
    </message>
    <message>
        <source>tracking lost: %1</source>
        <translation>トラッキング喪失: %1</translation>
    </message>
    <message>
        <source>%1: %2 annotations</source>
        <translation>%1: アノテーション %2 個</translation>
    </message>
    <message>
        <source>wrote %1</source>
        <translation>%1 を書き出しました</translation>
    </message>
    <message>
        <source>export needs --eaf FILE and --out FILE (.tsv, .txt or .csv)</source>
        <translation>export には --eaf FILE と --out FILE（.tsv、.txt、.csv）が必要です</translation>
    </message>
    <message>
        <source>info needs --eaf FILE</source>
        <translation>info には --eaf FILE が必要です</translation>
    </message>
    <message>
        <source>media %1 (%2), offset %3 s</source>
        <translation>メディア %1（%2）、オフセット %3 秒</translation>
    </message>
    <message>
        <source>tier %1 [%2]%3: %4 annotations, %5 labels</source>
        <translation>ティア %1 [%2]%3: アノテーション %4 個、ラベル %5 個</translation>
    </message>
    <message>
        <source>, vocabulary %1</source>
        <translation>、語彙 %1</translation>
    </message>
    <message>
        <source>auto, export or info</source>
        <translation>auto、export、info のいずれか</translation>
    </message>
    <message>
        <source>auto: the .eaf to write; export: the .tsv/.txt (tab) or .csv to write.</source>
        <translation>auto: 書き出す .eaf。export: 書き出す .tsv/.txt（タブ区切り）または .csv。</translation>
    </message>
    <message>
        <source>auto: OpenFace CSV for AU presence events and tracking loss.</source>
        <translation>auto: AU 出現イベントとトラッキング喪失に使う OpenFace CSV。</translation>
    </message>
    <message>
        <source>auto: shortest AU event kept, seconds (default 0.1).</source>
        <translation>auto: 残す AU イベントの最短の長さ、秒（既定 0.1）。</translation>
    </message>
    <message>
        <source>auto: any track file whose invalid samples become a tier.</source>
        <translation>auto: 無効なサンプルをティアにする任意のトラックファイル。</translation>
    </message>
    <message>
        <source>auto: a predicted blend-shape track ...</source>
        <translation>auto: 予測したブレンドシェイプのトラック ...</translation>
    </message>
    <message>
        <source>... and its ground truth: marks where the error is large.</source>
        <translation>... とその正解: 誤差が大きいところに印を付けます。</translation>
    </message>
    <message>
        <source>auto: per-frame mean absolute error above which to mark (default 0.1).</source>
        <translation>auto: 印を付けるフレームごとの平均絶対誤差のしきい値（既定 0.1）。</translation>
    </message>
    <message>
        <source>auto: the video the tiers belong to (written as the media descriptor).</source>
        <translation>auto: ティアが属する動画（メディア記述子として書き出します）。</translation>
    </message>
    <message>
        <source>export, info: the ELAN file to read.</source>
        <translation>export、info: 読み込む ELAN ファイル。</translation>
    </message>
    <message>
        <source>export: frames per second of the frame columns (default 30).</source>
        <translation>export: フレーム列の毎秒のフレーム数（既定 30）。</translation>
    </message>
    <message>
        <source>export: the tiers to export, comma-separated (default all).</source>
        <translation>export: 書き出すティア、カンマ区切り（既定はすべて）。</translation>
    </message>
    <message>
        <source>info: print a JSON object.</source>
        <translation>info: JSON オブジェクトを出力します。</translation>
    </message>
    <message>
        <source>Annotation files. &apos;auto&apos; writes automatic tiers (OpenFace AU events, tracking loss, large prediction errors) to an ELAN .eaf for a coder to correct; &apos;export&apos; writes an .eaf&apos;s tiers as ELAN-style tab-delimited text with times in seconds and frames; &apos;info&apos; lists an .eaf&apos;s tiers. See docs/annotation.md.</source>
        <translation>アノテーションファイル。&apos;auto&apos; は自動のティア（OpenFace の AU イベント、トラッキング喪失、予測の大きな誤差）を、コーダーが修正できるよう ELAN の .eaf に書き出します。&apos;export&apos; は .eaf のティアを、秒とフレームの時刻付きで ELAN 形式のタブ区切りテキストに書き出します。&apos;info&apos; は .eaf のティアを一覧にします。docs/annotation.md を参照。</translation>
    </message>
    <message>
        <source>give one action: auto, export or info</source>
        <translation>動作を 1 つ指定してください: auto、export、info</translation>
    </message>
    <message>
        <source>unknown action &apos;%1&apos; (auto, export or info)</source>
        <translation>不明な動作 &apos;%1&apos; です（auto、export、info）</translation>
    </message>
</context>
<context>
    <name>aubs::cli::audio</name>
    <message>
        <source>--%1 needs a level in dBFS between -120 and 0</source>
        <translation>--%1 には -120〜0 の dBFS のレベルが必要です</translation>
    </message>
    <message>
        <source>The video or audio file.</source>
        <translation>ビデオまたは音声のファイル。</translation>
    </message>
    <message>
        <source>The container&apos;s audio stream index (default: FFmpeg&apos;s best).</source>
        <translation>コンテナの音声ストリーム番号（既定: FFmpeg が選ぶ最良のもの）。</translation>
    </message>
    <message>
        <source>Write time,rms_dbfs,momentary_lufs per 10 ms frame.</source>
        <translation>10 ms ごとに time,rms_dbfs,momentary_lufs を書き出します。</translation>
    </message>
    <message>
        <source>Write the voice activity as the tier &quot;speech&quot;.</source>
        <translation>音声区間をティア &quot;speech&quot; として書き出します。</translation>
    </message>
    <message>
        <source>Write the decoded stream as 32-bit float WAV.</source>
        <translation>デコードしたストリームを 32 ビット浮動小数点の WAV として書き出します。</translation>
    </message>
    <message>
        <source>Voice activity onset level (default: from the file).</source>
        <translation>音声区間の開始レベル（既定: ファイルから決めます）。</translation>
    </message>
    <message>
        <source>Voice activity release level (default: onset - 6 dB).</source>
        <translation>音声区間の終了レベル（既定: 開始レベル - 6 dB）。</translation>
    </message>
    <message>
        <source>Print the summary as JSON.</source>
        <translation>要約を JSON で表示します。</translation>
    </message>
    <message>
        <source>Measures the audio stream of FILE: overall RMS and peak level (dBFS), EBU R128 integrated loudness
(LUFS) and loudness range (LU), and voice activity (energy with hysteresis). Times are on the
recording&apos;s clock: the stream&apos;s start relative to the video&apos;s first frame is added.</source>
        <translation>FILE の音声ストリームを測ります: 全体の RMS とピークレベル（dBFS）、EBU R128 の統合ラウドネス
（LUFS）とラウドネスレンジ（LU）、音声区間（ヒステリシス付きのエネルギー）。時刻は収録の
時計に合わせます: ビデオの最初のフレームに対するストリームの開始を足します。</translation>
    </message>
    <message>
        <source>no --in FILE given (see --help)</source>
        <translation>--in FILE が指定されていません（--help を参照）</translation>
    </message>
    <message>
        <source>--stream needs a stream index &gt;= 0</source>
        <translation>--stream には 0 以上のストリーム番号が必要です</translation>
    </message>
    <message>
        <source>seconds measured</source>
        <translation>測った秒数</translation>
    </message>
    <message>
        <source>  stream %1: %2, %3 Hz, %4 channels, %5 s, %6 ms after the video</source>
        <translation>  ストリーム %1: %2、%3 Hz、%4 チャンネル、%5 秒、ビデオの %6 ms 後</translation>
    </message>
    <message>
        <source>  level    RMS %1 dBFS, peak %2 dBFS</source>
        <translation>  レベル   RMS %1 dBFS、ピーク %2 dBFS</translation>
    </message>
    <message>
        <source>  R128     %1 LUFS integrated, range %2 LU</source>
        <translation>  R128     統合 %1 LUFS、レンジ %2 LU</translation>
    </message>
    <message>
        <source>  speech   %1 s in %2 intervals, %3 dBFS (onset %4, release %5 dBFS)</source>
        <translation>  発話     %2 区間で %1 秒、%3 dBFS（開始 %4、終了 %5 dBFS）</translation>
    </message>
    <message>
        <source>aubs audio: %1: %2 damaged packets skipped</source>
        <translation>aubs audio: %1: 壊れたパケット %2 個を読み飛ばしました</translation>
    </message>
</context>
<context>
    <name>aubs::cli::convert</name>
    <message>
        <source>Blend-shape track to read (any readable format).</source>
        <translation>読み込むブレンドシェイプのトラック（読める形式なら何でも）。</translation>
    </message>
    <message>
        <source>CSV file to write (replaced atomically).</source>
        <translation>書き出す CSV ファイル（アトミックに置き換えます）。</translation>
    </message>
    <message>
        <source>Output layout: livelinkface (Timecode, BlendShapeCount, 61 channels; the default) or plain (the paper&apos;s 52 PascalCase columns, no time).</source>
        <translation>出力のレイアウト: livelinkface（Timecode、BlendShapeCount、61 チャンネル。既定）または plain（論文の PascalCase の 52 列、時刻なし）。</translation>
    </message>
    <message>
        <source>Read IN as this format instead of detecting it.</source>
        <translation>IN を、形式を判定せずにこの形式として読みます。</translation>
    </message>
    <message>
        <source>Nominal rate of IN in Hz, for inputs without one.</source>
        <translation>IN の公称レート（Hz）。レートのない入力用。</translation>
    </message>
    <message>
        <source>Converts a blend-shape track (Live Link Face, plain CSV, EmoTalk .npy, MediaPipe, Audio2Face)
to a Live Link Face CSV or to the paper&apos;s 52-column CSV. Channels the input lacks are
written as 0 and reported on stderr.</source>
        <translation>ブレンドシェイプのトラック（Live Link Face、プレーン CSV、EmoTalk .npy、MediaPipe、Audio2Face）を
Live Link Face の CSV または論文の 52 列の CSV に変換します。入力にないチャンネルは
0 として書き出し、標準エラーに報告します。</translation>
    </message>
    <message>
        <source>expected IN and OUT (see --help)</source>
        <translation>IN と OUT が必要です（--help を参照）</translation>
    </message>
    <message>
        <source>--format is livelinkface or plain, got &apos;%1&apos;</source>
        <translation>--format は livelinkface か plain ですが、&apos;%1&apos; でした</translation>
    </message>
    <message>
        <source>unknown track --input-format &apos;%1&apos;</source>
        <translation>不明なトラックの --input-format &apos;%1&apos;</translation>
    </message>
    <message>
        <source>%1 is a %2 track, not blend shapes: only blend-shape tracks can be converted</source>
        <translation>%1 はブレンドシェイプではなく %2 のトラックです: 変換できるのはブレンドシェイプのトラックだけです</translation>
    </message>
</context>
<context>
    <name>aubs::cli::infer</name>
    <message>
        <source>--openface %1 is neither a file nor a folder</source>
        <translation>--openface %1 はファイルでもフォルダーでもありません</translation>
    </message>
    <message>
        <source>--out %1: cannot create the folder</source>
        <translation>--out %1: フォルダーを作成できません</translation>
    </message>
    <message>
        <source>A .pth checkpoint of the paper&apos;s code, a .aubsmodel manifest, or &apos;baseline&apos; (the built-in FACS-to-ARKit mapping).</source>
        <translation>論文のコードの .pth チェックポイント、.aubsmodel マニフェスト、または &apos;baseline&apos;（組み込みの FACS から ARKit への対応）。</translation>
    </message>
    <message>
        <source>An OpenFace CSV, or a folder of them.</source>
        <translation>OpenFace の CSV、またはそのフォルダー。</translation>
    </message>
    <message>
        <source>Output CSV for one input; for a folder, the folder receiving _pred_&lt;key&gt;.csv files.</source>
        <translation>1 つの入力では出力の CSV。フォルダーでは _pred_&lt;key&gt;.csv ファイルを受け取るフォルダー。</translation>
    </message>
    <message>
        <source>Skip the model&apos;s moving average (the paper&apos;s models were trained with it).</source>
        <translation>モデルの移動平均を省きます（論文のモデルは移動平均付きで学習されています）。</translation>
    </message>
    <message>
        <source>For a .pth: GRUNetPack, GRUNet, GRUNetNeg or FCNet (default: from the file name, then the keys).</source>
        <translation>.pth の場合: GRUNetPack、GRUNet、GRUNetNeg、FCNet のいずれか（既定: ファイル名から、次にキーから）。</translation>
    </message>
    <message>
        <source>Predicts ARKit blend shapes from OpenFace action units with the paper&apos;s GRU, another network of its code, or the FACS baseline, writing the paper&apos;s 52-column CSVs.</source>
        <translation>論文の GRU、そのコードの別のネットワーク、または FACS ベースラインで OpenFace のアクションユニットから ARKit のブレンドシェイプを予測し、論文の 52 列の CSV を書き出します。</translation>
    </message>
    <message>
        <source>--%1 is required</source>
        <translation>--%1 が必要です</translation>
    </message>
    <message>
        <source>model: %1</source>
        <translation>モデル: %1</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>警告: %1</translation>
    </message>
    <message>
        <source>%1 predictions (%2 frames) by %3; reading %4 s, inference %5 s, writing %6 s; %7 failed</source>
        <translation>%3 による予測 %1 件（%2 フレーム）。読み込み %4 秒、推論 %5 秒、書き出し %6 秒。失敗 %7 件</translation>
    </message>
</context>
<context>
    <name>aubs::cli::inspect</name>
    <message>
        <source>format</source>
        <translation>形式</translation>
    </message>
    <message>
        <source>entries</source>
        <translation>項目</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <source>rate</source>
        <translation>レート</translation>
    </message>
    <message>
        <source>%1 fps</source>
        <translation>%1 fps</translation>
    </message>
    <message>
        <source>duration</source>
        <translation>長さ</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>resolution</source>
        <translation>解像度</translation>
    </message>
    <message>
        <source>kind</source>
        <translation>種類</translation>
    </message>
    <message>
        <source>channels</source>
        <translation>チャンネル</translation>
    </message>
    <message>
        <source>samples</source>
        <translation>サンプル</translation>
    </message>
    <message>
        <source>%1 Hz nominal, %2 Hz measured</source>
        <translation>公称 %1 Hz、実測 %2 Hz</translation>
    </message>
    <message>
        <source>%1 s (%2 to %3 s)</source>
        <translation>%1 秒（%2 ～ %3 秒）</translation>
    </message>
    <message>
        <source>invalid</source>
        <translation>無効</translation>
    </message>
    <message>
        <source>%1 samples in %2 spans%3</source>
        <translation>%2 区間に %1 サンプル%3</translation>
    </message>
    <message>
        <source>notes</source>
        <translation>注記</translation>
    </message>
    <message>
        <source>Print a JSON array, one object per file.</source>
        <translation>ファイルごとに 1 つのオブジェクトを持つ JSON 配列を出力します。</translation>
    </message>
    <message>
        <source>Read every file as this format instead of detecting it (%1).</source>
        <translation>すべてのファイルを、形式を判定せずにこの形式として読みます（%1）。</translation>
    </message>
    <message>
        <source>Nominal rate in Hz for files without one (default: the format&apos;s).</source>
        <translation>レートのないファイルの公称レート（Hz）（既定: 形式の既定値）。</translation>
    </message>
    <message>
        <source>no FILE given (see --help)</source>
        <translation>FILE が指定されていません（--help を参照）</translation>
    </message>
    <message>
        <source>unknown track --format &apos;%1&apos;</source>
        <translation>不明なトラックの --format &apos;%1&apos;</translation>
    </message>
    <message>
        <source>meshes</source>
        <translation>メッシュ</translation>
    </message>
    <message>
        <source>%1, %2 vertices, %3 triangles, %4 morph targets</source>
        <translation>%1、頂点 %2、三角形 %3、モーフターゲット %4</translation>
    </message>
    <message>
        <source>%1: %2 vertices, %3 morph targets (%4 ARKit)</source>
        <translation>%1: 頂点 %2、モーフターゲット %3（ARKit %4）</translation>
    </message>
    <message>
        <source>(unnamed)</source>
        <translation>（名前なし）</translation>
    </message>
    <message>
        <source>size</source>
        <translation>サイズ</translation>
    </message>
    <message>
        <source>%1 x %2 x %3 (model units); face %4 x %5 x %6%7</source>
        <translation>%1 x %2 x %3（モデル単位）。顔 %4 x %5 x %6%7</translation>
    </message>
    <message>
        <source>: a figure, framed on its face</source>
        <translation>: 全身のモデル。顔を中心に表示します</translation>
    </message>
    <message>
        <source>ARKit</source>
        <translation>ARKit</translation>
    </message>
    <message>
        <source>%1 of 52 shapes driven</source>
        <translation>52 シェイプのうち %1 を駆動</translation>
    </message>
    <message>
        <source>missing</source>
        <translation>欠落</translation>
    </message>
    <message>
        <source>none</source>
        <translation>なし</translation>
    </message>
    <message>
        <source>mapped</source>
        <translation>対応付け</translation>
    </message>
    <message>
        <source>%1 target names%2</source>
        <translation>ターゲット名 %1 個%2</translation>
    </message>
    <message>
        <source>; renamed: </source>
        <translation>。名前の変換: </translation>
    </message>
    <message>
        <source>unmapped</source>
        <translation>未対応</translation>
    </message>
    <message>
        <source>audio</source>
        <translation>音声</translation>
    </message>
    <message>
        <source>stream %1: %2%3, %4 Hz, %5 channels, %6 s, starts at %7 s (%8 ms after the video)</source>
        <translation>ストリーム %1: %2%3、%4 Hz、%5 チャンネル、%6 秒、%7 秒に開始（ビデオの %8 ms 後）</translation>
    </message>
    <message>
        <source> (no decoder)</source>
        <translation>（デコーダーなし）</translation>
    </message>
    <message>
        <source>Track, video, timecode-table or avatar (glTF) files.</source>
        <translation>トラック、ビデオ、タイムコード表、またはアバター（glTF）のファイル。</translation>
    </message>
    <message>
        <source>Reports what each file is and holds: detected format, channels, samples, rate (Hz), duration (s),
invalid samples and their spans (first-last sample index), and what the reader inferred.
Videos: frames, fps, duration and resolution. Avatars (.glb, .gltf): meshes, vertices, morph
targets, the ARKit shape each drives and which of the 52 none does. Exit 2 when any file cannot be read.</source>
        <translation>各ファイルが何で、何を含むかを報告します: 検出した形式、チャンネル、サンプル数、レート（Hz）、長さ（秒）、
無効なサンプルとその範囲（最初と最後のサンプル番号）、読み込み時に推定したこと。
ビデオ: フレーム数、fps、長さ、解像度。アバター（.glb、.gltf）: メッシュ、頂点、モーフ
ターゲット、それぞれが駆動する ARKit シェイプ、52 のうちどれも駆動しないもの。読めないファイルがあれば終了コード 2。</translation>
    </message>
</context>
<context>
    <name>aubs::cli::lag</name>
    <message>
        <source>--channels expects AU:blendShape pairs separated by commas (e.g. AU26_r:jawOpen,AU45_r:eyeBlinkLeft), got &apos;%1&apos;</source>
        <translation>--channels にはカンマ区切りの AU:ブレンドシェイプ の組（例 AU26_r:jawOpen,AU45_r:eyeBlinkLeft）が必要ですが、&apos;%1&apos; でした</translation>
    </message>
    <message>
        <source>--channels names no pair</source>
        <translation>--channels に組がありません</translation>
    </message>
    <message>
        <source>unknown --method &apos;%1&apos; (one of: %2)</source>
        <translation>不明な --method &apos;%1&apos; です（%2 のいずれか）</translation>
    </message>
    <message>
        <source>method      %1</source>
        <translation>method      %1</translation>
    </message>
    <message>
        <source>max_lag     %1 samples at %2 Hz%3</source>
        <translation>max_lag     %1 サンプル（%2 Hz）%3</translation>
    </message>
    <message>
        <source> (refined %1)</source>
        <translation>（補正後 %1）</translation>
    </message>
    <message>
        <source>delay_s     %1</source>
        <translation>delay_s     %1</translation>
    </message>
    <message>
        <source>offset_s    %1  (ARKit track offset on the recording clock)</source>
        <translation>offset_s    %1  （収録の時計上の ARKit トラックのオフセット）</translation>
    </message>
    <message>
        <source>max_corr    %1</source>
        <translation>max_corr    %1</translation>
    </message>
    <message>
        <source>confidence  peak NCC %1, peak ratio %2</source>
        <translation>confidence  NCC のピーク %1、ピーク比 %2</translation>
    </message>
    <message>
        <source>openface    %1 frames, %2 fps  %3</source>
        <translation>openface    %1 フレーム、%2 fps  %3</translation>
    </message>
    <message>
        <source>arkit       %1 frames, %2 fps  %3%4</source>
        <translation>arkit       %1 フレーム、%2 fps  %3%4</translation>
    </message>
    <message>
        <source>  (outlier: frame counts differ by more than 60)</source>
        <translation>  （外れ値: フレーム数の差が 60 を超えます）</translation>
    </message>
    <message>
        <source>--openface-dir and --arkit-dir need --out FILE for the lag table</source>
        <translation>--openface-dir と --arkit-dir にはラグ表の --out FILE が必要です</translation>
    </message>
    <message>
        <source>unpaired OpenFace file (no ARKit file with its key): %1</source>
        <translation>対になる ARKit ファイル（同じキー）のない OpenFace ファイル: %1</translation>
    </message>
    <message>
        <source>unpaired ARKit file (no OpenFace file with its key): %1</source>
        <translation>対になる OpenFace ファイル（同じキー）のない ARKit ファイル: %1</translation>
    </message>
    <message>
        <source>duplicate key, file ignored: %1</source>
        <translation>キーが重複しているため無視したファイル: %1</translation>
    </message>
    <message>
        <source>%1 .csv files match neither key pattern (first: %2)</source>
        <translation>%1 個の .csv ファイルがどちらのキーのパターンにも合いません（最初: %2）</translation>
    </message>
    <message>
        <source>no OpenFace/ARKit pair found (shard %1/%2 of %3 pairs)</source>
        <translation>OpenFace と ARKit の組が見つかりません（%3 組のうちシャード %1/%2）</translation>
    </message>
    <message>
        <source>%1 pairs measured, %2 outliers, %3 failed, %4 unpaired; table: %5</source>
        <translation>%1 組を測定、外れ値 %2、失敗 %3、対なし %4。表: %5</translation>
    </message>
    <message>
        <source>OpenFace CSV (the reference track).</source>
        <translation>OpenFace の CSV（基準のトラック）。</translation>
    </message>
    <message>
        <source>ARKit blend-shape file: Live Link Face or plain CSV (the track to shift).</source>
        <translation>ARKit のブレンドシェイプファイル: Live Link Face またはプレーン CSV（ずらす側のトラック）。</translation>
    </message>
    <message>
        <source>Batch: folder of OpenFace CSVs, searched recursively.</source>
        <translation>一括: OpenFace CSV のフォルダー。再帰的に探します。</translation>
    </message>
    <message>
        <source>Batch: folder of ARKit CSVs, searched recursively.</source>
        <translation>一括: ARKit CSV のフォルダー。再帰的に探します。</translation>
    </message>
    <message>
        <source>Batch: the lag table to write (the paper&apos;s columns plus outlier).</source>
        <translation>一括: 書き出すラグ表（論文の列と外れ値）。</translation>
    </message>
    <message>
        <source>paper (default), ncc or ncc-time; see docs/align.md.</source>
        <translation>paper（既定）、ncc、ncc-time のいずれか。docs/align.md を参照。</translation>
    </message>
    <message>
        <source>Channel pairs scored together, AU:blendShape[,...] (default AU26_r:jawOpen).</source>
        <translation>まとめて評価するチャンネルの組、AU:ブレンドシェイプ[,...]（既定 AU26_r:jawOpen）。</translation>
    </message>
    <message>
        <source>Search only lags up to this many seconds either way.</source>
        <translation>前後それぞれこの秒数までのラグだけを探します。</translation>
    </message>
    <message>
        <source>Shortest overlap a lag may leave, fraction of the shorter track.</source>
        <translation>ラグが残すべき最短の重なり。短い方のトラックに対する割合。</translation>
    </message>
    <message>
        <source>ncc-time: the common time base (default: the higher frame rate).</source>
        <translation>ncc-time: 共通の時間軸（既定: 高い方のフレームレート）。</translation>
    </message>
    <message>
        <source>Refine the peak to a fraction of a frame (parabola; on in ncc, ncc-time).</source>
        <translation>ピークをフレームの端数まで補間します（放物線。ncc、ncc-time では有効）。</translation>
    </message>
    <message>
        <source>Regular expression with named groups participant, volume, script (or key) pairing the files (default: the paper&apos;s naming).</source>
        <translation>ファイルを対にする、名前付きグループ participant、volume、script（または key）を持つ正規表現（既定: 論文の命名）。</translation>
    </message>
    <message>
        <source>The ARKit side&apos;s pattern when it differs from --key-pattern.</source>
        <translation>ARKit 側のパターン（--key-pattern と異なる場合）。</translation>
    </message>
    <message>
        <source>Also write the paper&apos;s corrected pairs (ground_truth/ and au/ CSVs; outliers skipped).</source>
        <translation>論文の補正済みの組も書き出します（ground_truth/ と au/ の CSV。外れ値は除外）。</translation>
    </message>
    <message>
        <source>Batch: add offset_s, peak_ncc and peak_ratio columns.</source>
        <translation>一括: offset_s、peak_ncc、peak_ratio の列を加えます。</translation>
    </message>
    <message>
        <source>Single pair: print a JSON object.</source>
        <translation>1 組の場合: JSON オブジェクトを出力します。</translation>
    </message>
    <message>
        <source>Measures the lag between an OpenFace AU track and an ARKit track by cross-correlation (AU26_r/5 against jawOpen by default), as the paper does (--method paper) or with the better methods beside it. One pair: --openface and --arkit. A data set: --openface-dir, --arkit-dir and --out, pairing files by key.</source>
        <translation>OpenFace の AU トラックと ARKit のトラックのラグを相互相関で測ります（既定では AU26_r/5 と jawOpen）。論文と同じ方法（--method paper）のほか、より良い方法も使えます。1 組: --openface と --arkit。データセット: --openface-dir、--arkit-dir、--out で、キーによりファイルを対にします。</translation>
    </message>
    <message>
        <source>give either --openface and --arkit, or --openface-dir, --arkit-dir and --out</source>
        <translation>--openface と --arkit、または --openface-dir、--arkit-dir、--out のどちらかを指定してください</translation>
    </message>
    <message>
        <source>--openface and --arkit go together</source>
        <translation>--openface と --arkit は一緒に指定します</translation>
    </message>
    <message>
        <source>--openface-dir and --arkit-dir go together</source>
        <translation>--openface-dir と --arkit-dir は一緒に指定します</translation>
    </message>
    <message>
        <source>--out writes the batch lag table; one pair prints its lag (--json for JSON)</source>
        <translation>--out はバッチのラグ表を書き出します。1 組の場合はそのラグを表示します（JSON は --json）</translation>
    </message>
</context>
<context>
    <name>aubs::cli::live</name>
    <message>
        <source>%1 expects a port number from 0 to 65535, got &apos;%2&apos;</source>
        <translation>%1 には 0〜65535 のポート番号が必要ですが、&apos;%2&apos; でした</translation>
    </message>
    <message>
        <source>%1 expects an IPv4 or IPv6 address, got &apos;%2&apos;</source>
        <translation>%1 には IPv4 か IPv6 のアドレスが必要ですが、&apos;%2&apos; でした</translation>
    </message>
    <message>
        <source>--to expects HOST:PORT, got &apos;%1&apos;</source>
        <translation>--to には HOST:PORT が必要ですが、&apos;%1&apos; でした</translation>
    </message>
    <message>
        <source>Raw capture (datagrams back to back, as nc -ul writes them).</source>
        <translation>生キャプチャ（nc -ul が書くようにデータグラムを続けたもの）。</translation>
    </message>
    <message>
        <source>Receiver to send to (default 127.0.0.1:11111).</source>
        <translation>送り先の受信側（既定 127.0.0.1:11111）。</translation>
    </message>
    <message>
        <source>Sends a raw Live Link Face capture to a receiver (the studio, aubs live record, Unreal)
at its original pace: each packet at its phone frame time, in the file&apos;s order.</source>
        <translation>Live Link Face の生キャプチャを受信側（スタジオ、aubs live record、Unreal）に
元のペースで送ります: 各パケットを端末のフレーム時刻に、ファイルの順で。</translation>
    </message>
    <message>
        <source>expected one CAPTURE (see --help)</source>
        <translation>CAPTURE を 1 つ指定してください（--help を参照）</translation>
    </message>
    <message>
        <source>--to needs a port other than 0</source>
        <translation>--to には 0 以外のポートが必要です</translation>
    </message>
    <message>
        <source>aubs live send: %1 packets of %2 subject(s), %3 s, to %4 port %5</source>
        <translation>aubs live send: %2 サブジェクトの %1 パケット、%3 秒、%4 のポート %5 へ</translation>
    </message>
    <message>
        <source>packets sent</source>
        <translation>送ったパケット</translation>
    </message>
    <message>
        <source>aubs live send: %1 packets sent; the latest left %2 ms after its time</source>
        <translation>aubs live send: %1 パケットを送りました。最も遅れたものは予定の %2 ms 後に出ました</translation>
    </message>
    <message>
        <source>subject %1 (%2) from %3: %4 packets (%5 header-only), %6 frames, %7 lost, %8 repeated, %9 out of order</source>
        <translation>%3 からのサブジェクト %1（%2）: %4 パケット（ヘッダーのみ %5）、%6 フレーム、欠落 %7、重複 %8、順序違い %9</translation>
    </message>
    <message>
        <source>datagrams: %1 received, %2 refused%3</source>
        <translation>データグラム: 受信 %1、拒否 %2%3</translation>
    </message>
    <message>
        <source>last refused: %1</source>
        <translation>最後の拒否: %1</translation>
    </message>
    <message>
        <source>take written: %1</source>
        <translation>テイクを書きました: %1</translation>
    </message>
    <message>
        <source>Address to listen on (default: every IPv4 and IPv6 address).</source>
        <translation>待ち受けるアドレス（既定: すべての IPv4 と IPv6 アドレス）。</translation>
    </message>
    <message>
        <source>UDP port to listen on (default 11111, Live Link Face&apos;s; 0: any free port).</source>
        <translation>待ち受ける UDP ポート（既定 11111、Live Link Face のもの。0: 空いている任意のポート）。</translation>
    </message>
    <message>
        <source>Seconds to record (at most 86400).</source>
        <translation>記録する秒数（最大 86400）。</translation>
    </message>
    <message>
        <source>Take folder to create (one folder per phone inside).</source>
        <translation>作成するテイクのフォルダー（中に端末ごとのフォルダー）。</translation>
    </message>
    <message>
        <source>Slate name of the take (default aubs).</source>
        <translation>テイクのスレート名（既定 aubs）。</translation>
    </message>
    <message>
        <source>Also record this camera (a V4L2 device such as /dev/video0, or a video file as a stand-in).</source>
        <translation>このカメラも記録します（/dev/video0 などの V4L2 デバイス、または代わりのビデオファイル）。</translation>
    </message>
    <message>
        <source>Receives Live Link Face&apos;s stream for a while and writes what arrives as a take folder in
the app&apos;s layout (CSV, frame_log.csv with the host clock, take.json) per phone.</source>
        <translation>Live Link Face のストリームをしばらく受信し、届いたものを端末ごとにアプリの
レイアウトのテイクフォルダー（CSV、ホストクロック付きの frame_log.csv、take.json）として書きます。</translation>
    </message>
    <message>
        <source>expected --duration and --out (see --help)</source>
        <translation>--duration と --out が必要です（--help を参照）</translation>
    </message>
    <message>
        <source>--duration is at most %1 s, got %2</source>
        <translation>--duration は最大 %1 秒ですが、%2 でした</translation>
    </message>
    <message>
        <source>aubs live record: subject %1 from %2</source>
        <translation>aubs live record: %2 からのサブジェクト %1</translation>
    </message>
    <message>
        <source>aubs live record: listening on %1 port %2 for %3 s</source>
        <translation>aubs live record: %1 のポート %2 で %3 秒待ち受けます</translation>
    </message>
    <message>
        <source>aubs live record: subject %1 has sent nothing for %2 s</source>
        <translation>aubs live record: サブジェクト %1 から %2 秒間何も届いていません</translation>
    </message>
    <message>
        <source>camera: %1 frames</source>
        <translation>カメラ: %1 フレーム</translation>
    </message>
    <message>
        <source>no Live Link Face sample arrived in %1 s: nothing recorded</source>
        <translation>%1 秒間 Live Link Face のサンプルが届きませんでした: 何も記録していません</translation>
    </message>
    <message>
        <source>no Live Link Face sample arrived in %1 s: only the camera&apos;s video was recorded (%2)</source>
        <translation>%1 秒間 Live Link Face のサンプルが届きませんでした: カメラのビデオだけを記録しました（%2）</translation>
    </message>
    <message>
        <source>project: %1</source>
        <translation>プロジェクト: %1</translation>
    </message>
    <message>
        <source>aubs live send CAPTURE --to HOST:PORT      replay a raw capture at its pace
aubs live record --port P --duration S --out DIR   record a take from the stream</source>
        <translation>aubs live send CAPTURE --to HOST:PORT      生キャプチャを元のペースで再送
aubs live record --port P --duration S --out DIR   ストリームからテイクを記録</translation>
    </message>
    <message>
        <source>expected &apos;send&apos; or &apos;record&apos; (see aubs live --help), got &apos;%1&apos;</source>
        <translation>&apos;send&apos; か &apos;record&apos; が必要ですが（aubs live --help を参照）、&apos;%1&apos; でした</translation>
    </message>
</context>
<context>
    <name>aubs::cli::render</name>
    <message>
        <source>not built in: this aubs was built without VTK (AUBS_BUILD_GUI=OFF); use a build with the studio to render avatars</source>
        <translation>組み込まれていません: この aubs は VTK なし（AUBS_BUILD_GUI=OFF）でビルドされました。アバターの描画にはスタジオ付きのビルドを使ってください</translation>
    </message>
</context>
<context>
    <name>aubs::cli::split</name>
    <message>
        <source>A text file of recording keys, one per line (any order), or a data set&apos;s folder (its recordings keyed &lt;participant&gt;!&lt;volume&gt;!&lt;script&gt; from the file names, as the dataset panel keys them).</source>
        <translation>収録キーを 1 行に 1 つ（順不同）書いたテキストファイル、またはデータセットのフォルダー（データセットパネルと同じく、ファイル名から &lt;participant&gt;!&lt;volume&gt;!&lt;script&gt; のキーを付けます）。</translation>
    </message>
    <message>
        <source>Seed of torch.Generator().manual_seed (default 42, the paper&apos;s).</source>
        <translation>torch.Generator().manual_seed のシード（既定 42、論文のもの）。</translation>
    </message>
    <message>
        <source>Train, validation and test fractions (default the paper&apos;s 0.7,0.1,0.2).</source>
        <translation>学習、検証、テストの割合（既定は論文の 0.7,0.1,0.2）。</translation>
    </message>
    <message>
        <source>recording (the paper&apos;s split of the sorted keys) or participant (the sorted participants are split, each with all its recordings: no speaker in two parts).</source>
        <translation>recording（並べたキーを論文どおりに分割）または participant（並べた参加者を分割し、それぞれの収録をすべて付ける: 2 つの部分にまたがる話者はいません）。</translation>
    </message>
    <message>
        <source>Print {&quot;train&quot;: [...], &quot;validation&quot;: [...], &quot;test&quot;: [...]}.</source>
        <translation>{&quot;train&quot;: [...], &quot;validation&quot;: [...], &quot;test&quot;: [...]} を表示します。</translation>
    </message>
    <message>
        <source>Splits recording keys into train, validation and test parts as the paper&apos;s code did:
the keys sorted, then PyTorch&apos;s random_split(keys, [0.7, 0.1, 0.2],
generator=torch.Generator().manual_seed(42)), reproduced exactly (3,750 keys give
2,625 / 375 / 750). Without --json prints one line per key: part, tab, key.</source>
        <translation>論文のコードと同じく、収録キーを学習・検証・テストに分けます:
キーを並べ、PyTorch の random_split(keys, [0.7, 0.1, 0.2],
generator=torch.Generator().manual_seed(42)) を正確に再現します（3,750 キーで
2,625 / 375 / 750）。--json がなければ 1 キー 1 行で表示します: 部分、タブ、キー。</translation>
    </message>
    <message>
        <source>--keys FILE_OR_DIR is required</source>
        <translation>--keys FILE_OR_DIR が必要です</translation>
    </message>
    <message>
        <source>--seed expects a non-negative integer, got &apos;%1&apos;</source>
        <translation>--seed には 0 以上の整数が必要ですが、&apos;%1&apos; でした</translation>
    </message>
    <message>
        <source>--by is recording or participant, got &apos;%1&apos;</source>
        <translation>--by は recording か participant ですが、&apos;%1&apos; でした</translation>
    </message>
    <message>
        <source>aubs split: ignored (no recording key in its name): %1</source>
        <translation>aubs split: 無視しました（名前に収録キーがありません）: %1</translation>
    </message>
    <message>
        <source>aubs split: %1 train, %2 validation, %3 test</source>
        <translation>aubs split: 学習 %1、検証 %2、テスト %3</translation>
    </message>
</context>
<context>
    <name>aubs::cli::train</name>
    <message>
        <source>Corrected pairs as `aubs lag --export-aligned DIR` writes them (DIR/au, DIR/ground_truth).</source>
        <translation>`aubs lag --export-aligned DIR` が書く補正済みペア（DIR/au、DIR/ground_truth）。</translation>
    </message>
    <message>
        <source>OpenFace CSVs (the paper&apos;s names), paired with --arkit-dir, lag-corrected on the way.</source>
        <translation>OpenFace の CSV（論文の名前）。--arkit-dir と組にし、その場でラグを補正します。</translation>
    </message>
    <message>
        <source>ARKit captures (the paper&apos;s names).</source>
        <translation>ARKit のキャプチャ（論文の名前）。</translation>
    </message>
    <message>
        <source>paper (random_split of the sorted keys, PyTorch&apos;s exactly), participant (no speaker in two parts) or a JSON file {&quot;train&quot;: [...], &quot;validation&quot;: [...], &quot;test&quot;: [...]} (aubs split --json).</source>
        <translation>paper（並べたキーの random_split、PyTorch と完全に同じ）、participant（2 つの部分にまたがる話者なし）、または JSON ファイル {&quot;train&quot;: [...], &quot;validation&quot;: [...], &quot;test&quot;: [...]}（aubs split --json）。</translation>
    </message>
    <message>
        <source>Seed of the split (default 42, the paper&apos;s).</source>
        <translation>分割のシード（既定 42、論文のもの）。</translation>
    </message>
    <message>
        <source>Train, validation and test fractions (default 0.7,0.1,0.2).</source>
        <translation>学習、検証、テストの割合（既定 0.7,0.1,0.2）。</translation>
    </message>
    <message>
        <source>GRU hidden size (default 256).</source>
        <translation>GRU の隠れ層のサイズ（既定 256）。</translation>
    </message>
    <message>
        <source>Sequences per batch (default 8).</source>
        <translation>バッチあたりのシーケンス数（既定 8）。</translation>
    </message>
    <message>
        <source>rmse (sqrt(MSE + 1e-7), the default), mse or l1, per sequence, summed over the batch.</source>
        <translation>rmse（sqrt(MSE + 1e-7)、既定）、mse または l1。シーケンスごとに計算し、バッチで合計します。</translation>
    </message>
    <message>
        <source>Adam&apos;s learning rate (default 1e-3).</source>
        <translation>Adam の学習率（既定 1e-3）。</translation>
    </message>
    <message>
        <source>Adam&apos;s L2 weight decay (default 0).</source>
        <translation>Adam の L2 重み減衰（既定 0）。</translation>
    </message>
    <message>
        <source>none, step (StepLR), multistep (MultiStepLR) or cosine (CosineAnnealingLR).</source>
        <translation>none、step（StepLR）、multistep（MultiStepLR）または cosine（CosineAnnealingLR）。</translation>
    </message>
    <message>
        <source>StepLR&apos;s step_size in epochs (default 30).</source>
        <translation>StepLR の step_size（エポック、既定 30）。</translation>
    </message>
    <message>
        <source>MultiStepLR&apos;s milestones (default 30,60,90).</source>
        <translation>MultiStepLR の milestones（既定 30,60,90）。</translation>
    </message>
    <message>
        <source>StepLR / MultiStepLR factor (default 0.1).</source>
        <translation>StepLR / MultiStepLR の係数（既定 0.1）。</translation>
    </message>
    <message>
        <source>CosineAnnealingLR&apos;s T_max in epochs (default 100).</source>
        <translation>CosineAnnealingLR の T_max（エポック、既定 100）。</translation>
    </message>
    <message>
        <source>Epochs without a lower validation loss before stopping (default 10).</source>
        <translation>検証損失が下がらないまま止めるまでのエポック数（既定 10）。</translation>
    </message>
    <message>
        <source>At most this many epochs (default 100).</source>
        <translation>最大エポック数（既定 100）。</translation>
    </message>
    <message>
        <source>Dropout of the linear layer&apos;s outputs while training (default 0.1).</source>
        <translation>学習中の線形層の出力のドロップアウト（既定 0.1）。</translation>
    </message>
    <message>
        <source>Start from this GRUNetPack checkpoint instead of N(0, 0.01).</source>
        <translation>N(0, 0.01) の代わりにこの GRUNetPack のチェックポイントから始めます。</translation>
    </message>
    <message>
        <source>paper (a new random batch order every epoch) or none (the split&apos;s order).</source>
        <translation>paper（エポックごとに新しいランダムなバッチ順）または none（分割の順）。</translation>
    </message>
    <message>
        <source>Seed of the initial weights, batch order and dropout (default 42).</source>
        <translation>初期重み、バッチ順、ドロップアウトのシード（既定 42）。</translation>
    </message>
    <message>
        <source>Training threads (default 1; the same seed and threads give the same weights).</source>
        <translation>学習のスレッド数（既定 1。同じシードとスレッド数で同じ重みになります）。</translation>
    </message>
    <message>
        <source>best (the weights of the lowest validation loss, the default) or last (the paper&apos;s notebook).</source>
        <translation>best（検証損失が最小の重み、既定）または last（論文のノートブック）。</translation>
    </message>
    <message>
        <source>The model&apos;s name in the manifest and the studio.</source>
        <translation>マニフェストとスタジオでのモデルの名前。</translation>
    </message>
    <message>
        <source>Continue the interrupted run whose state is in DIR (NAME.training beside its --out).</source>
        <translation>状態が DIR（--out の隣の NAME.training）にある中断した学習を続けます。</translation>
    </message>
    <message>
        <source>Run every configuration of this JSON file (an object of option overrides per entry of &quot;configs&quot;); --out is then a folder and each configuration writes &lt;name&gt;.pth there.</source>
        <translation>この JSON ファイルのすべての構成を実行します（&quot;configs&quot; の各要素はオプションを上書きするオブジェクト）。このとき --out はフォルダーで、各構成はそこに &lt;name&gt;.pth を書きます。</translation>
    </message>
    <message>
        <source>The model to write: MODEL.pth, with MODEL.aubsmodel, MODEL.test-metrics.json and MODEL.test-predictions/ beside it.</source>
        <translation>書き出すモデル: MODEL.pth。隣に MODEL.aubsmodel、MODEL.test-metrics.json、MODEL.test-predictions/ を置きます。</translation>
    </message>
    <message>
        <source>Print each configuration&apos;s outcome as JSON at the end.</source>
        <translation>最後に各構成の結果を JSON で表示します。</translation>
    </message>
    <message>
        <source>--%1 expects a whole number of at least %2, got &apos;%3&apos;</source>
        <translation>--%1 には %2 以上の整数が必要ですが、&apos;%3&apos; でした</translation>
    </message>
    <message>
        <source>--%1 expects a number in [%2, %3), got &apos;%4&apos;</source>
        <translation>--%1 には [%2, %3) の数が必要ですが、&apos;%4&apos; でした</translation>
    </message>
    <message>
        <source>--%1 expects a non-negative integer, got &apos;%2&apos;</source>
        <translation>--%1 には 0 以上の整数が必要ですが、&apos;%2&apos; でした</translation>
    </message>
    <message>
        <source>--%1 is one of %2, got &apos;%3&apos;</source>
        <translation>--%1 は %2 のいずれかですが、&apos;%3&apos; でした</translation>
    </message>
    <message>
        <source>give either --pairs DIR or both --openface-dir and --arkit-dir</source>
        <translation>--pairs DIR か、--openface-dir と --arkit-dir の両方を指定してください</translation>
    </message>
    <message>
        <source>--milestones expects epochs separated by commas, got &apos;%1&apos;</source>
        <translation>--milestones にはカンマ区切りのエポックが必要ですが、&apos;%1&apos; でした</translation>
    </message>
    <message>
        <source>reading the data</source>
        <translation>データを読み込み中</translation>
    </message>
    <message>
        <source>%1data: %2 train (%3 frames), %4 validation, %5 test recordings</source>
        <translation>%1データ: 学習 %2 収録（%3 フレーム）、検証 %4 収録、テスト %5 収録</translation>
    </message>
    <message>
        <source>%1epoch %2/%3  train %4  validation %5  lr %6  %7 s%8</source>
        <translation>%1エポック %2/%3  学習 %4  検証 %5  学習率 %6  %7 秒%8</translation>
    </message>
    <message>
        <source>  best</source>
        <translation>  最良</translation>
    </message>
    <message>
        <source>aubs train: cancelled; the last finished epoch is kept in %1: continue with --resume %1</source>
        <translation>aubs train: キャンセルしました。最後に終わったエポックは %1 に残してあります: --resume %1 で続けられます</translation>
    </message>
    <message>
        <source>%1test (%2 recordings, epoch %3 kept: %4): RMSE %5  R2 %6  precision %7  recall %8</source>
        <translation>%1テスト（%2 収録、採用したエポック %3: %4）: RMSE %5  R2 %6  適合率 %7  再現率 %8</translation>
    </message>
    <message>
        <source>%1wrote %2, %3, %4, %5</source>
        <translation>%1書き出しました: %2、%3、%4、%5</translation>
    </message>
    <message>
        <source>expected {&quot;configs&quot;: [{&quot;name&quot;: ..., option: value, ...}, ...]} with at least one configuration</source>
        <translation>少なくとも 1 つの構成を持つ {&quot;configs&quot;: [{&quot;name&quot;: ..., option: value, ...}, ...]} が必要です</translation>
    </message>
    <message>
        <source>configs[%1] needs a &quot;name&quot; of its own, usable as a file name</source>
        <translation>configs[%1] にはファイル名に使える独自の &quot;name&quot; が必要です</translation>
    </message>
    <message>
        <source>configs[%1].%2 must be a number or a string</source>
        <translation>configs[%1].%2 は数か文字列でなければなりません</translation>
    </message>
    <message>
        <source>Trains the paper&apos;s GRUNetPack (GRU 17 -&gt; H, Linear -&gt; 52, Dropout, ReLU) with Adam, early stopping on the
validation loss, PyTorch&apos;s losses and schedulers, on the paper&apos;s split; prints one line per epoch
and the test metrics (core/metrics) of the kept weights. The training state is saved after every
epoch in MODEL.training/; Ctrl+C stops, --resume MODEL.training continues to the same weights.
Example: aubs train --pairs aligned/ --out GRUNetPack_RMSELoss_whole.pth</source>
        <translation>論文の GRUNetPack（GRU 17 -&gt; H、Linear -&gt; 52、Dropout、ReLU）を Adam、検証損失による早期終了、
PyTorch の損失とスケジューラーで、論文の分割で学習します。エポックごとに 1 行と、採用した重みの
テストの指標（core/metrics）を表示します。学習の状態はエポックごとに MODEL.training/ に保存します。
Ctrl+C で止まり、--resume MODEL.training で同じ重みまで続けられます。
例: aubs train --pairs aligned/ --out GRUNetPack_RMSELoss_whole.pth</translation>
    </message>
    <message>
        <source>--out MODEL.pth (or, with --sweep, a folder) is required</source>
        <translation>--out MODEL.pth（--sweep のときはフォルダー）が必要です</translation>
    </message>
    <message>
        <source>aubs train: --resume continues with the run&apos;s saved options; ignored: %1</source>
        <translation>aubs train: --resume は保存されたオプションで続けます。無視したもの: %1</translation>
    </message>
    <message>
        <source>cannot create the output folder</source>
        <translation>出力フォルダーを作れません</translation>
    </message>
    <message>
        <source>configuration %1: %2</source>
        <translation>構成 %1: %2</translation>
    </message>
</context>
<context>
    <name>aubs::infer::BatchPrediction</name>
    <message>
        <source>lacks some of the model&apos;s inputs (%1)</source>
        <translation>モデルの入力の一部がありません（%1）</translation>
    </message>
</context>
<context>
    <name>aubs::infer::Model</name>
    <message>
        <source>the state_dict has no %1 (its keys: %2)</source>
        <translation>state_dict に %1 がありません（キー: %2）</translation>
    </message>
    <message>
        <source>%1 has shape %2, expected %3 dimensions</source>
        <translation>%1 の形状は %2 ですが、%3 次元が必要です</translation>
    </message>
    <message>
        <source>%1: only one unidirectional GRU layer (the paper&apos;s models) is supported</source>
        <translation>%1: 対応するのは単方向の GRU 1 層（論文のモデル）だけです</translation>
    </message>
    <message>
        <source>%1 weights do not fit together: %2</source>
        <translation>%1 の重みの形が合いません: %2</translation>
    </message>
    <message>
        <source>the model has %1 outputs; a checkpoint names none, so only the paper&apos;s 52 (or 61 with rotations) are understood: describe other outputs in a .aubsmodel manifest</source>
        <translation>モデルの出力は %1 個です。チェックポイントは出力の名前を持たないため、論文の 52 個（回転付きで 61 個）しか解釈できません: それ以外の出力は .aubsmodel マニフェストで記述してください</translation>
    </message>
    <message>
        <source>manifest: %1</source>
        <translation>マニフェスト: %1</translation>
    </message>
    <message>
        <source>%1 must be an array of names</source>
        <translation>%1 は名前の配列である必要があります</translation>
    </message>
    <message>
        <source>%1 must hold only strings</source>
        <translation>%1 は文字列だけを持つ必要があります</translation>
    </message>
    <message>
        <source>input channel %1 is not an action unit</source>
        <translation>入力チャンネル %1 はアクションユニットではありません</translation>
    </message>
    <message>
        <source>output channel %1 is not an ARKit blend shape or rotation</source>
        <translation>出力チャンネル %1 は ARKit のブレンドシェイプでも回転でもありません</translation>
    </message>
    <message>
        <source>map entry %1 is not among the outputs</source>
        <translation>map の項目 %1 が出力にありません</translation>
    </message>
    <message>
        <source>map entry %1 has no &quot;weights&quot; object</source>
        <translation>map の項目 %1 に &quot;weights&quot; オブジェクトがありません</translation>
    </message>
    <message>
        <source>map entry %1 uses %2, which is not an input</source>
        <translation>map の項目 %1 は入力でない %2 を使っています</translation>
    </message>
    <message>
        <source>map entry %1: the weight of %2 is not a number</source>
        <translation>map の項目 %1: %2 の重みが数値ではありません</translation>
    </message>
    <message>
        <source>%1 (%2) from %3</source>
        <translation>%3 からの %1（%2）</translation>
    </message>
    <message>
        <source>architecture %1 is not one of GRUNetPack, GRUNet, GRUNetNeg, FCNet</source>
        <translation>アーキテクチャ %1 は GRUNetPack、GRUNet、GRUNetNeg、FCNet のいずれでもありません</translation>
    </message>
    <message>
        <source>%1, GRU hidden size %2, read from a PyTorch state_dict</source>
        <translation>%1、GRU の隠れ層のサイズ %2、PyTorch の state_dict から読み込み</translation>
    </message>
    <message>
        <source>%1, read from a PyTorch state_dict</source>
        <translation>%1、PyTorch の state_dict から読み込み</translation>
    </message>
    <message>
        <source>the model takes %1 inputs; a checkpoint names none, so only the paper&apos;s 17 OpenFace intensities are understood: describe other inputs in a .aubsmodel manifest</source>
        <translation>モデルの入力は %1 個です。チェックポイントは入力の名前を持たないため、論文の OpenFace の強度 17 個しか解釈できません: それ以外の入力は .aubsmodel マニフェストで記述してください</translation>
    </message>
    <message>
        <source>JSON error at byte %1: %2</source>
        <translation>バイト %1 で JSON のエラー: %2</translation>
    </message>
    <message>
        <source>&quot;format&quot; must be &quot;aubsmodel&quot;</source>
        <translation>&quot;format&quot; は &quot;aubsmodel&quot; である必要があります</translation>
    </message>
    <message>
        <source>only &quot;version&quot;: 1 is understood</source>
        <translation>解釈できるのは &quot;version&quot;: 1 だけです</translation>
    </message>
    <message>
        <source>&quot;architecture&quot; %1 is not one of %2</source>
        <translation>&quot;architecture&quot; %1 は %2 のいずれでもありません</translation>
    </message>
    <message>
        <source>input.preprocessing %1 is not &quot;moving_average&quot; or &quot;none&quot;</source>
        <translation>input.preprocessing %1 は &quot;moving_average&quot; でも &quot;none&quot; でもありません</translation>
    </message>
    <message>
        <source>input.window must be at least 1</source>
        <translation>input.window は 1 以上である必要があります</translation>
    </message>
    <message>
        <source>output.clamp supports only [0, 1]</source>
        <translation>output.clamp は [0, 1] にしか対応していません</translation>
    </message>
    <message>
        <source>&quot;weights&quot; must name the .pth checkpoint</source>
        <translation>&quot;weights&quot; には .pth チェックポイントを指定する必要があります</translation>
    </message>
    <message>
        <source>output.clamp is only for LinearMap models (the paper&apos;s networks are not clamped)</source>
        <translation>output.clamp は LinearMap のモデル専用です（論文のネットワークはクランプしません）</translation>
    </message>
    <message>
        <source>input.channels names %1 channels, the network takes %2</source>
        <translation>input.channels は %1 チャンネルを挙げていますが、ネットワークの入力は %2 です</translation>
    </message>
    <message>
        <source>output.channels names %1 channels, the network gives %2</source>
        <translation>output.channels は %1 チャンネルを挙げていますが、ネットワークの出力は %2 です</translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation>開けません: %1</translation>
    </message>
    <message>
        <source>a manifest of %1 bytes is too large</source>
        <translation>%1 バイトのマニフェストは大きすぎます</translation>
    </message>
</context>
<context>
    <name>aubs::infer::Prediction</name>
    <message>
        <source>(AU track)</source>
        <translation>（AU トラック）</translation>
    </message>
    <message>
        <source>raw intensities</source>
        <translation>生の強度</translation>
    </message>
    <message>
        <source>%1-frame trailing moving average with mean fill</source>
        <translation>%1 フレームの後方移動平均（平均値で補完）</translation>
    </message>
    <message>
        <source>predicted by %1 from %2; input: %3 AU intensities x %4, %5</source>
        <translation>%2 から %1 で予測。入力: AU 強度 %3 個 x %4、%5</translation>
    </message>
    <message>
        <source>the model needs channel %1, which the track lacks</source>
        <translation>モデルにはチャンネル %1 が必要ですが、トラックにありません</translation>
    </message>
    <message>
        <source>%1 is missing at frame %2 (time %3 s): the model needs every value</source>
        <translation>フレーム %2（時刻 %3 秒）で %1 が欠けています: モデルにはすべての値が必要です</translation>
    </message>
    <message>
        <source>%1 frames are fewer than the %2-frame moving average needs (use raw input)</source>
        <translation>%1 フレームは %2 フレームの移動平均に足りません（生の入力を使ってください）</translation>
    </message>
</context>
<context>
    <name>aubs::infer::StateDictPickle</name>
    <message>
        <source>%1, byte %2: %3</source>
        <translation>%1、バイト %2: %3</translation>
    </message>
    <message>
        <source>the pickle ends inside an opcode&apos;s argument</source>
        <translation>pickle がオペコードの引数の途中で終わっています</translation>
    </message>
    <message>
        <source>a GLOBAL name is not terminated</source>
        <translation>GLOBAL の名前が終端していません</translation>
    </message>
    <message>
        <source>the pickle&apos;s stack grows beyond %1 values</source>
        <translation>pickle のスタックが %1 個の値を超えて伸びています</translation>
    </message>
    <message>
        <source>stack underflow</source>
        <translation>スタックのアンダーフロー</translation>
    </message>
    <message>
        <source>no MARK before this opcode</source>
        <translation>このオペコードの前に MARK がありません</translation>
    </message>
    <message>
        <source>SETITEM(S) on a %1, not a dict</source>
        <translation>dict ではなく %1 に対する SETITEM(S)</translation>
    </message>
    <message>
        <source>SETITEMS with an odd number of values</source>
        <translation>値の数が奇数の SETITEMS</translation>
    </message>
    <message>
        <source>APPEND(S) on a %1, not a list</source>
        <translation>list ではなく %1 に対する APPEND(S)</translation>
    </message>
    <message>
        <source>forbidden global %1: a state_dict needs only OrderedDict, tensor rebuilding and storage types; the checkpoint is not loaded</source>
        <translation>禁止されたグローバル %1: state_dict に必要なのは OrderedDict、テンソルの再構築、ストレージ型だけです。チェックポイントは読み込みません</translation>
    </message>
    <message>
        <source>tensor %1 is a %2, expected a tuple of ints</source>
        <translation>テンソル %1 は %2 で、整数のタプルが必要です</translation>
    </message>
    <message>
        <source>tensor %1 holds a %2, expected ints</source>
        <translation>テンソル %1 は %2 を持っていますが、整数が必要です</translation>
    </message>
    <message>
        <source>persistent id is not (&apos;storage&apos;, torch.&lt;Type&gt;Storage, key, location, numel)</source>
        <translation>永続 ID が (&apos;storage&apos;, torch.&lt;Type&gt;Storage, key, location, numel) ではありません</translation>
    </message>
    <message>
        <source>storage %1 has a negative size</source>
        <translation>ストレージ %1 のサイズが負です</translation>
    </message>
    <message>
        <source>REDUCE on a %1: only allow-listed globals can be called</source>
        <translation>%1 に対する REDUCE: 呼び出せるのは許可リストのグローバルだけです</translation>
    </message>
    <message>
        <source>REDUCE arguments are a %1, not a tuple</source>
        <translation>REDUCE の引数がタプルではなく %1 です</translation>
    </message>
    <message>
        <source>OrderedDict called with arguments</source>
        <translation>OrderedDict が引数付きで呼ばれました</translation>
    </message>
    <message>
        <source>_rebuild_tensor_v2 arguments are not (storage, offset, size, stride, requires_grad, hooks)</source>
        <translation>_rebuild_tensor_v2 の引数が (storage, offset, size, stride, requires_grad, hooks) ではありません</translation>
    </message>
    <message>
        <source>tensor size and stride have different lengths</source>
        <translation>テンソルの size と stride の長さが異なります</translation>
    </message>
    <message>
        <source>_rebuild_parameter arguments are not (tensor, requires_grad, hooks)</source>
        <translation>_rebuild_parameter の引数が (tensor, requires_grad, hooks) ではありません</translation>
    </message>
    <message>
        <source>%1 cannot be called</source>
        <translation>%1 は呼び出せません</translation>
    </message>
    <message>
        <source>pickle protocol %1 is not supported (2 to 5 are)</source>
        <translation>pickle プロトコル %1 には対応していません（対応は 2～5）</translation>
    </message>
    <message>
        <source>an integer of %1 bytes is too large</source>
        <translation>%1 バイトの整数は大きすぎます</translation>
    </message>
    <message>
        <source>memo entry %1 was never stored</source>
        <translation>メモの項目 %1 は一度も格納されていません</translation>
    </message>
    <message>
        <source>STACK_GLOBAL needs two strings</source>
        <translation>STACK_GLOBAL には 2 つの文字列が必要です</translation>
    </message>
    <message>
        <source>BUILD of a %1 with a %2 state: only a dict&apos;s metadata may be set</source>
        <translation>%2 の状態による %1 の BUILD: 設定できるのは dict のメタデータだけです</translation>
    </message>
    <message>
        <source>pickle opcode 0x%1%2 is not allowed in a state_dict</source>
        <translation>pickle のオペコード 0x%1%2 は state_dict では許されません</translation>
    </message>
    <message>
        <source>the pickle has no STOP opcode</source>
        <translation>pickle に STOP オペコードがありません</translation>
    </message>
    <message>
        <source>%1 holds a %2, not a state_dict (a dict of tensors)</source>
        <translation>%1 は state_dict（テンソルの dict）ではなく %2 を持っています</translation>
    </message>
    <message>
        <source>%1: a state_dict key is a %2, not a string</source>
        <translation>%1: state_dict のキーが文字列ではなく %2 です</translation>
    </message>
    <message>
        <source>%1: %2 is a %3, not a tensor</source>
        <translation>%1: %2 はテンソルではなく %3 です</translation>
    </message>
</context>
<context>
    <name>aubs::infer::TorchCheckpoint</name>
    <message>
        <source>zip archive without &lt;archive&gt;/data.pkl: not a PyTorch checkpoint</source>
        <translation>&lt;archive&gt;/data.pkl のない zip アーカイブ: PyTorch のチェックポイントではありません</translation>
    </message>
    <message>
        <source>tensor %1 has dtype %2; float32 or float64 expected</source>
        <translation>テンソル %1 の dtype は %2 です。float32 か float64 が必要です</translation>
    </message>
    <message>
        <source>tensor %1: storage entry %2 is missing</source>
        <translation>テンソル %1: ストレージの項目 %2 がありません</translation>
    </message>
    <message>
        <source>tensor %1: storage of %2 elements exceeds the 1 GiB limit</source>
        <translation>テンソル %1: %2 要素のストレージが 1 GiB の上限を超えています</translation>
    </message>
    <message>
        <source>tensor %1: storage entry %2 has %3 bytes, the pickle says %4 elements (%5 bytes)</source>
        <translation>テンソル %1: ストレージの項目 %2 は %3 バイトですが、pickle では %4 要素（%5 バイト）です</translation>
    </message>
    <message>
        <source>tensor %1 has a negative dimension %2</source>
        <translation>テンソル %1 に負の次元 %2 があります</translation>
    </message>
    <message>
        <source>tensor %1 of shape %2 is too large</source>
        <translation>形状 %2 のテンソル %1 は大きすぎます</translation>
    </message>
    <message>
        <source>tensor %1 of shape %2 has strides %3: only contiguous tensors are read</source>
        <translation>形状 %2 のテンソル %1 のストライドは %3 です: 読めるのは連続したテンソルだけです</translation>
    </message>
    <message>
        <source>tensor %1 of shape %2 at offset %3 reaches outside its storage of %4 elements</source>
        <translation>オフセット %3 にある形状 %2 のテンソル %1 が、%4 要素のストレージの外に達しています</translation>
    </message>
    <message>
        <source>%1 says %2; only little-endian checkpoints are read</source>
        <translation>%1 は %2 です。読めるのはリトルエンディアンのチェックポイントだけです</translation>
    </message>
    <message>
        <source>tensor %1: storage %2 is described with two different sizes</source>
        <translation>テンソル %1: ストレージ %2 が 2 つの異なるサイズで記述されています</translation>
    </message>
</context>
<context>
    <name>aubs::infer::ZipArchive</name>
    <message>
        <source>file not found</source>
        <translation>ファイルが見つかりません</translation>
    </message>
    <message>
        <source>not a zip archive (PyTorch checkpoints written by torch.save since PyTorch 1.6 are zip files; the older format is not read)</source>
        <translation>zip アーカイブではありません（PyTorch 1.6 以降の torch.save が書くチェックポイントは zip ファイルです。古い形式は読めません）</translation>
    </message>
    <message>
        <source>unreadable zip directory entry</source>
        <translation>読めない zip のディレクトリ項目</translation>
    </message>
    <message>
        <source>zip entry %1 is missing</source>
        <translation>zip の項目 %1 がありません</translation>
    </message>
    <message>
        <source>zip entry %1 declares %2 bytes, more than the %3 allowed</source>
        <translation>zip の項目 %1 は %2 バイトと宣言しており、許される %3 バイトを超えています</translation>
    </message>
    <message>
        <source>zip entry %1 cannot be opened</source>
        <translation>zip の項目 %1 を開けません</translation>
    </message>
    <message>
        <source>zip entry %1 is truncated or larger than its declared %2 bytes</source>
        <translation>zip の項目 %1 が途中で切れているか、宣言した %2 バイトより大きくなっています</translation>
    </message>
    <message>
        <source>zip entry %1 fails its CRC check</source>
        <translation>zip の項目 %1 が CRC 検査に失敗しました</translation>
    </message>
</context>
<context>
    <name>aubs::live</name>
    <message>
        <source>datagram ends at byte %1 inside the length of the %2</source>
        <translation>データグラムが %2 の長さの途中、バイト %1 で終わっています</translation>
    </message>
    <message>
        <source>%1 length %2 at byte %3 is past the end of the datagram (%4 bytes left)</source>
        <translation>バイト %3 の %1 の長さ %2 がデータグラムの終わりを超えています（残り %4 バイト）</translation>
    </message>
    <message>
        <source>%1 at byte %2 is not UTF-8</source>
        <translation>バイト %2 の %1 は UTF-8 ではありません</translation>
    </message>
    <message>
        <source>empty datagram</source>
        <translation>空のデータグラム</translation>
    </message>
    <message>
        <source>packet version %1, expected %2 (Live Link Face in ARKit mode; MetaHuman Animator streams and other versions are not read)</source>
        <translation>パケットのバージョンは %1 ですが、%2 が必要です（ARKit モードの Live Link Face。MetaHuman Animator のストリームやほかのバージョンは読みません）</translation>
    </message>
    <message>
        <source>datagram ends at byte %1 inside the frame time (%2 bytes)</source>
        <translation>データグラムがフレーム時刻（%2 バイト）の途中、バイト %1 で終わっています</translation>
    </message>
    <message>
        <source>frame rate %1/%2 is not a positive rate</source>
        <translation>フレームレート %1/%2 は正のレートではありません</translation>
    </message>
    <message>
        <source>blend-shape count %1 at byte %2, expected %3</source>
        <translation>バイト %2 のブレンドシェイプ数は %1 ですが、%3 が必要です</translation>
    </message>
    <message>
        <source>datagram of %1 bytes ends inside the %2 values (needs %3)</source>
        <translation>%1 バイトのデータグラムが %2 個の値の途中で終わっています（%3 バイト必要）</translation>
    </message>
    <message>
        <source>value %1 (%2) is not a finite number</source>
        <translation>値 %1（%2）は有限の数ではありません</translation>
    </message>
    <message>
        <source>%1 bytes after the values (a packet ends at byte %2)</source>
        <translation>値の後ろに %1 バイトあります（パケットはバイト %2 で終わります）</translation>
    </message>
    <message>
        <source>empty capture: no packet</source>
        <translation>空のキャプチャ: パケットがありません</translation>
    </message>
    <message>
        <source>byte %1: not a Live Link Face packet (%2)</source>
        <translation>バイト %1: Live Link Face のパケットではありません（%2）</translation>
    </message>
    <message>
        <source>no packet ends where the next could start</source>
        <translation>次のパケットが始まれる位置で終わるパケットがありません</translation>
    </message>
    <message>
        <source>%1 packets, all header-only: no sample in the capture</source>
        <translation>%1 パケット、すべてヘッダーのみ: キャプチャにサンプルがありません</translation>
    </message>
    <message>
        <source>raw Live Link Face capture: %1 packets (%2 header-only) from %3 subject(s)</source>
        <translation>Live Link Face の生キャプチャ: %3 サブジェクトから %1 パケット（ヘッダーのみ %2）</translation>
    </message>
    <message>
        <source>subject %1 read; times from the phone&apos;s frame times at %2 fps</source>
        <translation>サブジェクト %1 を読みました。時刻は %2 fps の端末のフレーム時刻から</translation>
    </message>
    <message>
        <source>subject %1 not read (one track per file: the first subject with values)</source>
        <translation>サブジェクト %1 は読みませんでした（1 ファイル 1 トラック: 値のある最初のサブジェクト）</translation>
    </message>
    <message>
        <source>frames: %1 lost, %2 repeated (dropped), %3 out of order (put in place), %4 restarts</source>
        <translation>フレーム: 欠落 %1、重複 %2（破棄）、順序違い %3（並べ直し）、再開 %4</translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation>開けません: %1</translation>
    </message>
    <message>
        <source>no host clock time in its first line</source>
        <translation>最初の行にホストクロックの時刻がありません</translation>
    </message>
    <message>
        <source>a take without any phone&apos;s rows has no project</source>
        <translation>どの端末の行もないテイクにはプロジェクトがありません</translation>
    </message>
    <message>
        <source>camera</source>
        <translation>カメラ</translation>
    </message>
    <message>
        <source>cannot write: %1</source>
        <translation>書き込めません: %1</translation>
    </message>
    <message>
        <source>no take.json: not a take folder</source>
        <translation>take.json がありません: テイクのフォルダーではありません</translation>
    </message>
    <message>
        <source>not a JSON object: %1</source>
        <translation>JSON オブジェクトではありません: %1</translation>
    </message>
    <message>
        <source>%1: a partial last line of %2 bytes cut</source>
        <translation>%1: 途中で切れた最後の行（%2 バイト）を取り除きました</translation>
    </message>
    <message>
        <source>cannot cut the partial last line: %1</source>
        <translation>途中で切れた最後の行を取り除けません: %1</translation>
    </message>
    <message>
        <source>the take folder exists and is not empty: a take is never written over another</source>
        <translation>テイクのフォルダーがすでにあり、空ではありません: テイクをほかのテイクの上に書くことはありません</translation>
    </message>
    <message>
        <source>cannot create the take folder</source>
        <translation>テイクのフォルダーを作れません</translation>
    </message>
    <message>
        <source>no &apos;csv&apos; naming the take&apos;s CSV: not a take recorded by aubs</source>
        <translation>テイクの CSV を示す &apos;csv&apos; がありません: aubs で録ったテイクではありません</translation>
    </message>
    <message>
        <source>frame_log.csv: %1 line(s) without their row dropped</source>
        <translation>frame_log.csv: 対応する行のない %1 行を破棄しました</translation>
    </message>
    <message>
        <source>%1 lines for %2 rows: the frame log was not written by aubs</source>
        <translation>%2 行に対して %1 行: このフレームログは aubs が書いたものではありません</translation>
    </message>
    <message>
        <source>take recovered: %1 rows</source>
        <translation>テイクを復元しました: %1 行</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: not recovered: %2</source>
        <translation>%1: 復元できませんでした: %2</translation>
    </message>
    <message>
        <source>cannot open the video file standing in for a camera</source>
        <translation>カメラの代わりのビデオファイルを開けません</translation>
    </message>
    <message>
        <source>cannot open the camera (V4L2): no such device, or it is in use</source>
        <translation>カメラ（V4L2）を開けません: デバイスがないか、使用中です</translation>
    </message>
    <message>
        <source>the camera reports a frame size of %1 x %2</source>
        <translation>カメラが報告するフレームサイズは %1 x %2 です</translation>
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation>フォルダーを作れません</translation>
    </message>
    <message>
        <source>cannot write a Motion-JPEG AVI here</source>
        <translation>ここには Motion-JPEG の AVI を書き込めません</translation>
    </message>
    <message>
        <source>the camera stand-in %1 ended after %2 frames: video stopped, the take goes on</source>
        <translation>カメラの代わりの %1 が %2 フレームで終わりました: ビデオを止めました。テイクは続きます</translation>
    </message>
    <message>
        <source>the camera %1 stopped delivering frames after %2: video stopped, the take goes on</source>
        <translation>カメラ %1 は %2 の後にフレームを送らなくなりました: ビデオを止めました。テイクは続きます</translation>
    </message>
    <message>
        <source>%1: cannot write: %2; video stopped, the take goes on</source>
        <translation>%1: 書き込めません: %2。ビデオを止めました。テイクは続きます</translation>
    </message>
</context>
<context>
    <name>aubs::live::CaptureSender</name>
    <message>
        <source>cannot send packet %1 to %2 port %3: %4</source>
        <translation>パケット %1 を %2 のポート %3 に送れません: %4</translation>
    </message>
</context>
<context>
    <name>aubs::live::Receiver</name>
    <message>
        <source>cannot listen on %1 port %2: %3</source>
        <translation>%1 のポート %2 で待ち受けできません: %3</translation>
    </message>
    <message>
        <source>datagram of %1 bytes from %2 dropped: %3</source>
        <translation>%2 からの %1 バイトのデータグラムを破棄しました: %3</translation>
    </message>
    <message>
        <source>subject &apos;%1&apos; from %2 ignored: already %3 subjects</source>
        <translation>%2 からのサブジェクト &apos;%1&apos; を無視しました: すでに %3 サブジェクトあります</translation>
    </message>
</context>
<context>
    <name>aubs::live::TakeRecorder</name>
    <message>
        <source>the take folder exists and is not empty: a take is never written over another</source>
        <translation>テイクのフォルダーがすでにあり、空ではありません: テイクをほかのテイクの上に書くことはありません</translation>
    </message>
    <message>
        <source>cannot create the take folder</source>
        <translation>テイクのフォルダーを作れません</translation>
    </message>
    <message>
        <source>recording of subject %1 stopped, the rows so far are kept: %2</source>
        <translation>サブジェクト %1 の記録を止めました。ここまでの行は残します: %2</translation>
    </message>
</context>
<context>
    <name>aubs::metrics</name>
    <message>
        <source>not an `aubs metrics --json` output (expected &quot;tool&quot;: &quot;aubs metrics&quot; and a &quot;recordings&quot; array)</source>
        <translation>`aubs metrics --json` の出力ではありません（&quot;tool&quot;: &quot;aubs metrics&quot; と &quot;recordings&quot; 配列が必要です）</translation>
    </message>
    <message>
        <source>recordings[%1] has no &quot;key&quot;</source>
        <translation>recordings[%1] に &quot;key&quot; がありません</translation>
    </message>
    <message>
        <source>empty file; expected the CSV header of `aubs metrics --out FILE.csv`</source>
        <translation>空のファイルです。`aubs metrics --out FILE.csv` の CSV ヘッダーが必要です</translation>
    </message>
    <message>
        <source>missing column &apos;%1&apos; (expected the header of `aubs metrics --out FILE.csv`)</source>
        <translation>列 &apos;%1&apos; がありません（`aubs metrics --out FILE.csv` のヘッダーが必要です）</translation>
    </message>
    <message>
        <source>%1 fields, expected %2</source>
        <translation>フィールドが %1 個です。%2 個必要です</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a whole number (column %2)</source>
        <translation>&apos;%1&apos; は整数ではありません（%2 列目）</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number (column %2)</source>
        <translation>&apos;%1&apos; は数値ではありません（%2 列目）</translation>
    </message>
    <message>
        <source>prediction</source>
        <translation>予測</translation>
    </message>
    <message>
        <source>frames</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <source>key</source>
        <translation>キー</translation>
    </message>
    <message>
        <source>mean (%1 recordings)</source>
        <translation>平均（%1 収録）</translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation>開けません: %1</translation>
    </message>
    <message>
        <source>invalid JSON at byte %1: %2</source>
        <translation>%1 バイト目の JSON が不正です: %2</translation>
    </message>
    <message>
        <source>was computed with other settings than %1; shards must share every option</source>
        <translation>%1 とは異なる設定で計算されています。シャードはすべてのオプションを共有する必要があります</translation>
    </message>
    <message>
        <source>recording %1 (%2) is also in another input; were the same shard&apos;s outputs given twice?</source>
        <translation>収録 %1（%2）は別の入力にもあります。同じシャードの出力を 2 回指定しませんでしたか?</translation>
    </message>
    <message>
        <source>no such file or folder</source>
        <translation>そのようなファイルやフォルダーはありません</translation>
    </message>
    <message>
        <source>not an `aubs compare-video --out FILE.json` output (expected &quot;tool&quot;: &quot;aubs compare-video&quot; and &quot;frames&quot;)</source>
        <translation>`aubs compare-video --out FILE.json` の出力ではありません（&quot;tool&quot;: &quot;aubs compare-video&quot; と &quot;frames&quot; が必要です）</translation>
    </message>
    <message>
        <source>frame %1 is %2x%3 but %4&apos;s is %5x%6; render both at one size</source>
        <translation>フレーム %1 は %2x%3 ですが、%4 のものは %5x%6 です。両方を同じサイズで描画してください</translation>
    </message>
    <message>
        <source>label (recordings)</source>
        <translation>ラベル（収録）</translation>
    </message>
</context>
<context>
    <name>aubs::report</name>
    <message>
        <source>Summary</source>
        <translation>概要</translation>
    </message>
    <message>
        <source>Prediction set</source>
        <translation>予測セット</translation>
    </message>
    <message>
        <source>Average</source>
        <translation>平均</translation>
    </message>
    <message>
        <source>Recordings</source>
        <translation>収録</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <source>frame-weighted</source>
        <translation>フレーム加重</translation>
    </message>
    <message>
        <source>Per recording, over the flattened frames × 52 values: RMSE = sqrt(mean((p − t)²) + 1e-7) (the paper&apos;s RMSELoss), MAE = mean |p − t|, R² = 1 − Σ(t − p)² / Σ(t − mean t)² (torchmetrics R2Score on the flat vector, one pooled value), cosine similarity of the flat vectors; activation precision = #(p and t active) / #(p active), recall = #(p and t active) / #(t active), %1. Frames compared in %2 mode: %3.</source>
        <translation>収録ごとに、平坦化したフレーム × 52 個の値で計算: RMSE = sqrt(mean((p − t)²) + 1e-7)（論文の RMSELoss）、MAE = mean |p − t|、R² = 1 − Σ(t − p)² / Σ(t − mean t)²（平坦化したベクトルに対する torchmetrics の R2Score、全体で 1 つの値）、平坦化したベクトルのコサイン類似度。活性化の適合率 = #(p と t が活性) / #(p が活性)、再現率 = #(p と t が活性) / #(t が活性)、%1。フレームの比較は %2 モード: %3。</translation>
    </message>
    <message>
        <source>active meaning above %1</source>
        <translation>活性とは %1 を超えること</translation>
    </message>
    <message>
        <source>active meaning not exactly zero, as the paper</source>
        <translation>活性とは厳密に 0 でないこと（論文と同じ）</translation>
    </message>
    <message>
        <source>by index, truncated to the shorter stream, as the paper</source>
        <translation>フレーム番号で対応付け、短い方のストリームに切り詰め（論文と同じ）</translation>
    </message>
    <message>
        <source>predictions interpolated linearly at ground-truth timestamps</source>
        <translation>予測を正解データのタイムスタンプで線形補間</translation>
    </message>
    <message>
        <source>Per blend shape</source>
        <translation>ブレンドシェイプ別</translation>
    </message>
    <message>
        <source>RMSE per blend shape</source>
        <translation>ブレンドシェイプ別の RMSE</translation>
    </message>
    <message>
        <source>RMSE (lower is better)</source>
        <translation>RMSE（低いほど良い）</translation>
    </message>
    <message>
        <source>Mean over recordings of each shape&apos;s RMSE (its frames only).</source>
        <translation>各シェイプの RMSE（そのシェイプのフレームのみ）の収録間の平均。</translation>
    </message>
    <message>
        <source>R² per blend shape</source>
        <translation>ブレンドシェイプ別の R²</translation>
    </message>
    <message>
        <source>R² (higher is better; clipped at −1)</source>
        <translation>R²（高いほど良い。−1 で打ち切り）</translation>
    </message>
    <message>
        <source>Shapes the ground truth never moves have no R² (no bar).</source>
        <translation>正解データで一度も動かないシェイプには R² がありません（棒なし）。</translation>
    </message>
    <message>
        <source>Activation recall per blend shape</source>
        <translation>ブレンドシェイプ別の活性化の再現率</translation>
    </message>
    <message>
        <source>recall</source>
        <translation>再現率</translation>
    </message>
    <message>
        <source>Share of the ground truth&apos;s active frames the prediction also activates.</source>
        <translation>正解データで活性なフレームのうち、予測も活性にしている割合。</translation>
    </message>
    <message>
        <source>Blend shape</source>
        <translation>ブレンドシェイプ</translation>
    </message>
    <message>
        <source>Region</source>
        <translation>部位</translation>
    </message>
    <message>
        <source>RMSE</source>
        <translation>RMSE</translation>
    </message>
    <message>
        <source>MAE</source>
        <translation>MAE</translation>
    </message>
    <message>
        <source>R²</source>
        <translation>R²</translation>
    </message>
    <message>
        <source>Pearson r</source>
        <translation>ピアソン r</translation>
    </message>
    <message>
        <source>Precision</source>
        <translation>適合率</translation>
    </message>
    <message>
        <source>Recall</source>
        <translation>再現率</translation>
    </message>
    <message>
        <source>Means over recordings of the per-shape scores; – where undefined (a shape that never moves or never activates).</source>
        <translation>シェイプ別スコアの収録間の平均。定義できない場合は –（一度も動かない、または一度も活性にならないシェイプ）。</translation>
    </message>
    <message>
        <source>no compared recording has this key</source>
        <translation>このキーを持つ比較済みの収録はありません</translation>
    </message>
    <message>
        <source>Recording %1</source>
        <translation>収録 %1</translation>
    </message>
    <message>
        <source>%1: RMSE %2, R² %3, precision %4, recall %5 over %6 frames</source>
        <translation>%1: RMSE %2、R² %3、適合率 %4、再現率 %5（%6 フレーム）</translation>
    </message>
    <message>
        <source>%1. %2.</source>
        <translation>%1。%2。</translation>
    </message>
    <message>
        <source>The recording with the median RMSE of %1 (a typical take)</source>
        <translation>%1 の RMSE が中央値の収録（典型的なテイク）</translation>
    </message>
    <message>
        <source>The recording asked for</source>
        <translation>指定された収録</translation>
    </message>
    <message>
        <source>time (s, ground-truth clock)</source>
        <translation>時間 (s、正解データの時計)</translation>
    </message>
    <message>
        <source>weight</source>
        <translation>ウェイト</translation>
    </message>
    <message>
        <source>ground truth</source>
        <translation>正解データ</translation>
    </message>
    <message>
        <source>Shapes shown: %1 (%2).</source>
        <translation>表示したシェイプ: %1（%2）。</translation>
    </message>
    <message>
        <source>the four the ground truth moves most</source>
        <translation>正解データで最もよく動く 4 つ</translation>
    </message>
    <message>
        <source>as asked</source>
        <translation>指定どおり</translation>
    </message>
    <message>
        <source>Absolute error |prediction − ground truth| of %1, every blend shape over time</source>
        <translation>%1 の絶対誤差 |予測 − 正解データ|、すべてのブレンドシェイプの時間変化</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>時間 (s)</translation>
    </message>
    <message>
        <source>|error|</source>
        <translation>|誤差|</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>キー</translation>
    </message>
    <message>
        <source>By %1</source>
        <translation>%1 別</translation>
    </message>
    <message>
        <source>Lag between OpenFace and ARKit</source>
        <translation>OpenFace と ARKit の間のラグ</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>項目</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>平均</translation>
    </message>
    <message>
        <source>Median</source>
        <translation>中央値</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>最小</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>最大</translation>
    </message>
    <message>
        <source>max_lag (frames)</source>
        <translation>max_lag（フレーム）</translation>
    </message>
    <message>
        <source>delay (s; the paper&apos;s delay_ms column)</source>
        <translation>遅延 (s。論文の delay_ms 列)</translation>
    </message>
    <message>
        <source>max_corr</source>
        <translation>max_corr</translation>
    </message>
    <message>
        <source>%1 recordings from %2: lag of AU26_r against JawOpen by cross-correlation (au_bs_lagMeasure). Negative max_lag: the ARKit stream starts later.</source>
        <translation>%2 の %1 件の収録: 相互相関による JawOpen に対する AU26_r のラグ（au_bs_lagMeasure）。max_lag が負: ARKit のストリームが後から始まります。</translation>
    </message>
    <message>
        <source>Recordings per lag</source>
        <translation>ラグ別の収録数</translation>
    </message>
    <message>
        <source>recordings</source>
        <translation>収録数</translation>
    </message>
    <message>
        <source>%1 frames</source>
        <translation>%1 フレーム</translation>
    </message>
    <message>
        <source>Video comparison</source>
        <translation>動画の比較</translation>
    </message>
    <message>
        <source>%1 against %2: %3 frames compared (%4 and %5 in the files), %6x%7. Mean SSIM %8 (grayscale, %9 window); mean PSNR %10 dB over %11 differing frames, %12 frames identical. PSNR uses peak 255 in double precision over the colour frames; the paper&apos;s notebook subtracted uint8 arrays, which wraps squared differences modulo 256 (its value is kept per frame in video.csv as psnr_paper_uint8).</source>
        <translation>%1 と %2 の比較: %3 フレームを比較（ファイル内ではそれぞれ %4 と %5）、%6x%7。平均 SSIM %8（グレースケール、%9 ウィンドウ）。異なる %11 フレームでの平均 PSNR %10 dB、同一のフレーム %12。PSNR はカラーフレームに対しピーク 255、倍精度で計算しています。論文のノートブックは uint8 配列どうしを引き算しており、二乗差が 256 を法として折り返されます（その値はフレームごとに video.csv の psnr_paper_uint8 に残しています）。</translation>
    </message>
    <message>
        <source>the notebook&apos;s 7×7 uniform</source>
        <translation>ノートブックの 7×7 一様</translation>
    </message>
    <message>
        <source>11×11 Gaussian</source>
        <translation>11×11 ガウシアン</translation>
    </message>
    <message>
        <source>SSIM per frame</source>
        <translation>フレームごとの SSIM</translation>
    </message>
    <message>
        <source>PSNR per frame (identical frames omitted)</source>
        <translation>フレームごとの PSNR（同一のフレームは省略）</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <source>Frame %1, the lowest SSIM (%2)</source>
        <translation>フレーム %1、SSIM が最も低いフレーム（%2）</translation>
    </message>
    <message>
        <source>Left: %1; middle: %2; right: the SSIM map (dark = different) with regions over 40 px boxed, as the notebook draws them.</source>
        <translation>左: %1、中央: %2、右: SSIM マップ（暗いほど異なる）。40 px を超える領域を、ノートブックと同じく枠で囲んでいます。</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>問題</translation>
    </message>
    <message>
        <source>File</source>
        <translation>ファイル</translation>
    </message>
    <message>
        <source>ground truth without prediction</source>
        <translation>予測のない正解データ</translation>
    </message>
    <message>
        <source>%1 prediction without ground truth</source>
        <translation>正解データのない %1 の予測</translation>
    </message>
    <message>
        <source>name does not match the key pattern</source>
        <translation>名前がキーのパターンに一致しない</translation>
    </message>
    <message>
        <source>key found twice</source>
        <translation>キーが重複</translation>
    </message>
    <message>
        <source>could not be read or compared</source>
        <translation>読み込みまたは比較ができなかった</translation>
    </message>
    <message>
        <source>Files left out</source>
        <translation>除外したファイル</translation>
    </message>
    <message>
        <source>Provenance</source>
        <translation>来歴</translation>
    </message>
    <message>
        <source>Created %1 by aubs %2. Command: %3</source>
        <translation>%1 に aubs %2 で作成。コマンド: %3</translation>
    </message>
    <message>
        <source>Settings: %1</source>
        <translation>設定: %1</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>役割</translation>
    </message>
    <message>
        <source>Bytes</source>
        <translation>バイト</translation>
    </message>
    <message>
        <source>%1 input files.</source>
        <translation>入力ファイル %1 個。</translation>
    </message>
    <message>
        <source>%1 recordings, prediction sets %2, %3 mode · aubs %4 · %5</source>
        <translation>収録 %1 件、予測セット %2、%3 モード · aubs %4 · %5</translation>
    </message>
    <message>
        <source>lag table</source>
        <translation>ラグ表</translation>
    </message>
    <message>
        <source>video</source>
        <translation>動画</translation>
    </message>
    <message>
        <source>No recording could be compared: see the files left out below.</source>
        <translation>比較できた収録はありません: 下の「除外したファイル」を見てください。</translation>
    </message>
    <message>
        <source>cannot create the folder</source>
        <translation>フォルダーを作成できません</translation>
    </message>
    <message>
        <source>cannot be read for its hash: %1</source>
        <translation>ハッシュを計算するために読み込めません: %1</translation>
    </message>
    <message>
        <source>read error while hashing</source>
        <translation>ハッシュ計算中の読み込みエラー</translation>
    </message>
    <message>
        <source>Per annotation label</source>
        <translation>アノテーションのラベル別</translation>
    </message>
    <message>
        <source>RMSE per label</source>
        <translation>ラベル別の RMSE</translation>
    </message>
    <message>
        <source>Mean over the recordings that have the label of the RMSE over that label&apos;s frames.</source>
        <translation>そのラベルのフレームでの RMSE を、そのラベルを持つ収録で平均した値。</translation>
    </message>
    <message>
        <source>Label</source>
        <translation>ラベル</translation>
    </message>
    <message>
        <source>Each label&apos;s frames scored on their own (pooled over its intervals within a recording), then averaged over recordings as the paper does.</source>
        <translation>各ラベルのフレームを単独で評価し（収録内ではそのラベルの区間をまとめて）、論文と同じく収録間で平均しています。</translation>
    </message>
    <message>
        <source>Coding agreement</source>
        <translation>コーディングの一致度</translation>
    </message>
    <message>
        <source>AU / label</source>
        <translation>AU / ラベル</translation>
    </message>
    <message>
        <source>kappa</source>
        <translation>カッパ</translation>
    </message>
    <message>
        <source>precision</source>
        <translation>適合率</translation>
    </message>
    <message>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <source>events (reference / other)</source>
        <translation>イベント（基準 / 比較）</translation>
    </message>
    <message>
        <source>matched</source>
        <translation>一致</translation>
    </message>
    <message>
        <source>mean |onset| s</source>
        <translation>平均 |オンセット| s</translation>
    </message>
    <message>
        <source>mean |offset| s</source>
        <translation>平均 |オフセット| s</translation>
    </message>
    <message>
        <source>%1 against %2 over %3 frames%4 (%5). Cohen&apos;s kappa frame by frame; precision and recall take the first as the reference; events matched one to one by overlap.</source>
        <translation>%1 と %2 を %3 フレームで比較%4（%5）。Cohen のカッパ係数はフレームごと。適合率と再現率は前者を基準とします。イベントは重なりで 1 対 1 に対応付けています。</translation>
    </message>
    <message>
        <source>, %1 OpenFace frames without tracking left out</source>
        <translation>、トラッキングのない OpenFace の %1 フレームを除外</translation>
    </message>
    <message>
        <source>agreement</source>
        <translation>一致度</translation>
    </message>
    <message>
        <source>paper mean</source>
        <translation>論文の平均</translation>
    </message>
    <message>
        <source>%1% interval</source>
        <translation>%1% 区間</translation>
    </message>
    <message>
        <source>Paper mean: the mean over recordings, each counting once, as the paper reports it; interval: %1% bootstrap interval of that mean over recordings (%2 resamples, seed %3). Frame-weighted: each recording weighs by its frames.</source>
        <translation>論文の平均: 論文の報告どおり、各収録を 1 回ずつ数えた収録の平均。区間: その平均の収録に対する %1% ブートストラップ区間（リサンプル %2 回、シード %3）。フレーム加重: 各収録をフレーム数で重み付け。</translation>
    </message>
    <message>
        <source>Rows in Live Link Face order (eyes, jaw, mouth, brows, cheeks, nose, tongue); colour scale to the largest error.%1</source>
        <translation>行は Live Link Face の順（目、顎、口、眉、頬、鼻、舌）。色の目盛りは最大の誤差まで。%1</translation>
    </message>
    <message>
        <source> Each column is the largest error of its %1 frames.</source>
        <translation> 各列はその %1 フレームのうち最大の誤差です。</translation>
    </message>
</context>
<context>
    <name>aubs::studio::Demo</name>
    <message>
        <source>&lt;p&gt;&lt;b&gt;This demo combines recordings that are not of the same take.&lt;/b&gt; No public recording has both a face video and an ARKit capture of the same performance, so the tracks do not correspond frame by frame: the demo shows how the studio works, not how well a model performs.&lt;/p&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Ground truth&lt;/b&gt;: a real iPhone ARKit capture made with Epic&apos;s Live Link Face (S07-001.csv, from alexdjulin/LiveLinkFace-CSV-Retarget-For-Motionbuilder, MIT licence, © 2021 Alexandre Donciu-Julin).&lt;/li&gt;&lt;li&gt;&lt;b&gt;Video&lt;/b&gt;: a face video by Wolfgang Langer on Pexels (Pexels licence), as shipped in the py-feat test data (cosanlab/py-feat, MIT licence).&lt;/li&gt;&lt;li&gt;&lt;b&gt;AU input&lt;/b&gt;: a real OpenFace 2.0 output (OpenFace_Test.csv, py-feat test data, MIT licence, © 2022 py-feat authors), from yet another video.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Prediction&lt;/b&gt;: this project&apos;s FACS-to-ARKit baseline model run on that OpenFace output (aubs infer --model baseline).&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Details: resources/demo/NOTICE.md.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;このデモは、同じテイクではない収録を組み合わせています。&lt;/b&gt;同じ演技の顔動画と ARKit キャプチャーを両方備えた公開収録はないため、トラックはフレーム単位で対応していません。このデモが示すのはスタジオの使い方であり、モデルの性能ではありません。&lt;/p&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;正解データ&lt;/b&gt;: Epic の Live Link Face で作成した実際の iPhone ARKit キャプチャー（S07-001.csv、alexdjulin/LiveLinkFace-CSV-Retarget-For-Motionbuilder より、MIT licence、© 2021 Alexandre Donciu-Julin）。&lt;/li&gt;&lt;li&gt;&lt;b&gt;動画&lt;/b&gt;: Pexels の Wolfgang Langer による顔動画（Pexels licence）。py-feat のテストデータ（cosanlab/py-feat、MIT licence）に含まれているものです。&lt;/li&gt;&lt;li&gt;&lt;b&gt;AU 入力&lt;/b&gt;: 実際の OpenFace 2.0 の出力（OpenFace_Test.csv、py-feat のテストデータ、MIT licence、© 2022 py-feat authors）。さらに別の動画から得たものです。&lt;/li&gt;&lt;li&gt;&lt;b&gt;予測&lt;/b&gt;: その OpenFace 出力に対して、このプロジェクトの FACS から ARKit へのベースラインモデルを実行した結果（aubs infer --model baseline）。&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;詳細: resources/demo/NOTICE.md&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>aubs::studio::ExportReportDialog</name>
    <message>
        <source>The current recording</source>
        <translation>現在の収録</translation>
    </message>
    <message>
        <source>The data set of the dataset panel</source>
        <translation>データセットパネルのデータセット</translation>
    </message>
    <message>
        <source>Also write the PDF</source>
        <translation>PDF も書き出す</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>書き出し</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>キャンセル</translation>
    </message>
    <message>
        <source>Open report</source>
        <translation>レポートを開く</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>レポートの書き出し</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>参照…</translation>
    </message>
    <message>
        <source>Open a data set in the dataset panel first.</source>
        <translation>先にデータセットパネルでデータセットを開いてください。</translation>
    </message>
    <message>
        <source>Paper: frames by index</source>
        <translation>論文: フレーム番号で対応付け</translation>
    </message>
    <message>
        <source>Time: predictions interpolated at ground-truth times</source>
        <translation>時間: 予測を正解データの時刻で補間</translation>
    </message>
    <message>
        <source>Shapes whose curves the report plots; none checked: the four the ground truth moves most.</source>
        <translation>レポートにカーブを描くシェイプ。何も選ばなければ正解データで最もよく動く 4 つ。</translation>
    </message>
    <message>
        <source>Output (HTML):</source>
        <translation>出力 (HTML):</translation>
    </message>
    <message>
        <source>Title:</source>
        <translation>タイトル:</translation>
    </message>
    <message>
        <source>Report on:</source>
        <translation>対象:</translation>
    </message>
    <message>
        <source>Mode:</source>
        <translation>モード:</translation>
    </message>
    <message>
        <source>Shapes to plot:</source>
        <translation>描くシェイプ:</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>キャンセルしています…</translation>
    </message>
    <message>
        <source>Choose where to write the report.</source>
        <translation>レポートの書き出し先を選んでください。</translation>
    </message>
    <message>
        <source>(File &gt; Export report)</source>
        <translation>（ファイル &gt; レポートの書き出し）</translation>
    </message>
    <message>
        <source>Computing the metrics and writing the report…</source>
        <translation>指標を計算してレポートを書いています…</translation>
    </message>
    <message>
        <source>Cancelled: nothing was written.</source>
        <translation>キャンセルしました: 何も書き出していません。</translation>
    </message>
    <message>
        <source>The report could not be written: %1</source>
        <translation>レポートを書き出せませんでした: %1</translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation>%1 を書き出しました。</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) could not be read (listed in the report).</source>
        <translation>
            <numerusform>%n 個のファイルを読み込めませんでした（レポートに記載）。</numerusform>
        </translation>
    </message>
    <message>
        <source>HTML report (*.html)</source>
        <translation>HTML レポート (*.html)</translation>
    </message>
    <message>
        <source>Only outside the annotations the metrics panel leaves out (%1)</source>
        <translation>指標パネルが除外するアノテーションの外側のみ（%1）</translation>
    </message>
    <message>
        <source>Only inside the annotations the metrics panel scores (%1)</source>
        <translation>指標パネルが評価するアノテーションの内側のみ（%1）</translation>
    </message>
    <message>
        <source>(File &gt; Export report, scored outside %1)</source>
        <translation>（ファイル &gt; レポートの書き出し、%1 の外側で評価）</translation>
    </message>
    <message>
        <source>(File &gt; Export report, scored inside %1)</source>
        <translation>（ファイル &gt; レポートの書き出し、%1 の内側で評価）</translation>
    </message>
</context>
<context>
    <name>aubs::studio::MainWindow</name>
    <message>
        <source>Projects and recordings (*.aubs *.csv *.npy *.json *.mp4 *.mkv *.avi *.wmv *.mov);;aubs projects (*.aubs);;All files (*)</source>
        <translation>プロジェクトと録画 (*.aubs *.csv *.npy *.json *.mp4 *.mkv *.avi *.wmv *.mov);;aubs プロジェクト (*.aubs);;すべてのファイル (*)</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>開く(&amp;O)…</translation>
    </message>
    <message>
        <source>&amp;Add files to the recording…</source>
        <translation>録画にファイルを追加(&amp;A)…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>最近使ったファイル(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation>プロジェクトを保存(&amp;S)</translation>
    </message>
    <message>
        <source>Save project &amp;as…</source>
        <translation>名前を付けてプロジェクトを保存(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Close recording</source>
        <translation>録画を閉じる(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>編集(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>元に戻す(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>やり直し(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation>再生(&amp;P)</translation>
    </message>
    <message>
        <source>Play / pause</source>
        <translation>再生 / 一時停止</translation>
    </message>
    <message>
        <source>Previous frame</source>
        <translation>前のフレーム</translation>
    </message>
    <message>
        <source>Next frame</source>
        <translation>次のフレーム</translation>
    </message>
    <message>
        <source>Back one second</source>
        <translation>1 秒戻る</translation>
    </message>
    <message>
        <source>Forward one second</source>
        <translation>1 秒進む</translation>
    </message>
    <message>
        <source>Go to start</source>
        <translation>先頭へ</translation>
    </message>
    <message>
        <source>Go to end</source>
        <translation>末尾へ</translation>
    </message>
    <message>
        <source>Faster</source>
        <translation>速く</translation>
    </message>
    <message>
        <source>Slower</source>
        <translation>遅く</translation>
    </message>
    <message>
        <source>Normal speed</source>
        <translation>通常の速度</translation>
    </message>
    <message>
        <source>Clear loop</source>
        <translation>ループを解除</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation>レイアウトを初期状態に戻す(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>言語(&amp;L)</translation>
    </message>
    <message>
        <source>Follow the system</source>
        <translation>システムの設定に従う</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>言語</translation>
    </message>
    <message>
        <source>The new language applies when the studio starts again.</source>
        <translation>新しい言語はスタジオの次回起動時に反映されます。</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <source>Open the &amp;demo</source>
        <translation>デモを開く(&amp;D)</translation>
    </message>
    <message>
        <source>About this &amp;demo…</source>
        <translation>このデモについて(&amp;D)…</translation>
    </message>
    <message>
        <source>About this demo</source>
        <translation>このデモについて</translation>
    </message>
    <message>
        <source>&amp;About aubs-studio</source>
        <translation>aubs-studio について(&amp;A)</translation>
    </message>
    <message>
        <source>About aubs-studio</source>
        <translation>aubs-studio について</translation>
    </message>
    <message>
        <source>&lt;p&gt;&lt;b&gt;aubs-studio %1&lt;/b&gt;&lt;/p&gt;&lt;p&gt;A studio for research on facial action units and ARKit blend shapes.&lt;/p&gt;&lt;p&gt;GPL-3.0-or-later.&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;aubs-studio %1&lt;/b&gt;&lt;/p&gt;&lt;p&gt;顔のアクションユニットと ARKit ブレンドシェイプの研究のためのスタジオ。&lt;/p&gt;&lt;p&gt;GPL-3.0-or-later&lt;/p&gt;</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>無題</translation>
    </message>
    <message>
        <source>%1[*] — aubs-studio</source>
        <translation>%1[*] — aubs-studio</translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s):</source>
        <translation>
            <numerusform>%n 件の問題:</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot open</source>
        <translation>開けません</translation>
    </message>
    <message>
        <source>Open one project at a time (got %1 projects and %2 other files).</source>
        <translation>プロジェクトは一度に 1 つずつ開いてください（プロジェクト %1 個とその他のファイル %2 個が指定されました）。</translation>
    </message>
    <message numerus="yes">
        <source>Add %n file(s)</source>
        <translation>
            <numerusform>%n 個のファイルを追加</numerusform>
        </translation>
    </message>
    <message>
        <source>Some files could not be opened</source>
        <translation>開けなかったファイルがあります</translation>
    </message>
    <message>
        <source>Cannot open the project</source>
        <translation>プロジェクトを開けません</translation>
    </message>
    <message>
        <source>Missing files</source>
        <translation>見つからないファイル</translation>
    </message>
    <message numerus="yes">
        <source>%n file(s) of this project could not be read. The tracks are kept (marked &quot;missing&quot; in the timeline) and saving keeps them; locate the files now or later with a right-click on the track.</source>
        <translation>
            <numerusform>このプロジェクトの %n 個のファイルを読み込めませんでした。トラックは残され（タイムラインに「見つかりません」と表示）、保存しても失われません。今すぐ、または後でトラックを右クリックしてファイルの場所を指定してください。</numerusform>
        </translation>
    </message>
    <message>
        <source>Locate files…</source>
        <translation>ファイルの場所を指定…</translation>
    </message>
    <message>
        <source>Later</source>
        <translation>後で</translation>
    </message>
    <message>
        <source>Locate %1</source>
        <translation>%1 の場所を指定</translation>
    </message>
    <message>
        <source>Cannot use this file</source>
        <translation>このファイルは使えません</translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation>プロジェクトを保存できません</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <source>Save project</source>
        <translation>プロジェクトを保存</translation>
    </message>
    <message>
        <source>aubs projects (*.aubs)</source>
        <translation>aubs プロジェクト (*.aubs)</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>開く</translation>
    </message>
    <message>
        <source>Add files</source>
        <translation>ファイルを追加</translation>
    </message>
    <message>
        <source>No demo</source>
        <translation>デモがありません</translation>
    </message>
    <message>
        <source>The demo (resources/demo/demo.aubs) was not found; set AUBS_DEMO_DIR to its folder.</source>
        <translation>デモ（resources/demo/demo.aubs）が見つかりません。AUBS_DEMO_DIR にそのフォルダーを設定してください。</translation>
    </message>
    <message>
        <source>an unsaved recording</source>
        <translation>未保存の録画</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>未保存の作業の復元</translation>
    </message>
    <message numerus="yes">
        <source>The studio did not close normally. Recover the unsaved changes to %1 (%n track(s), saved %2)?</source>
        <translation>
            <numerusform>スタジオは正常に終了しませんでした。%1 への未保存の変更（トラック %n 個、%2 に自動保存）を復元しますか？</numerusform>
        </translation>
    </message>
    <message>
        <source>Recovered changes</source>
        <translation>復元した変更</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>復元できません</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>未保存の変更</translation>
    </message>
    <message>
        <source>Save the changes to this recording first?</source>
        <translation>先にこの録画への変更を保存しますか？</translation>
    </message>
    <message>
        <source>&amp;Export report…</source>
        <translation>レポートの書き出し(&amp;E)…</translation>
    </message>
</context>
<context>
    <name>aubs::studio::Panels</name>
    <message>
        <source>Video</source>
        <translation>動画</translation>
    </message>
    <message>
        <source>Channels</source>
        <translation>チャンネル</translation>
    </message>
    <message>
        <source>Curves</source>
        <translation>カーブ</translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation>タイムライン</translation>
    </message>
    <message>
        <source>Metrics</source>
        <translation>指標</translation>
    </message>
    <message>
        <source>Dataset</source>
        <translation>データセット</translation>
    </message>
    <message>
        <source>Annotations</source>
        <translation>アノテーション</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>モデル</translation>
    </message>
    <message>
        <source>Avatar</source>
        <translation>アバター</translation>
    </message>
    <message>
        <source>Lag</source>
        <translation>ラグ</translation>
    </message>
    <message>
        <source>Audio</source>
        <translation>音声</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>ライブ</translation>
    </message>
    <message>
        <source>Training</source>
        <translation>学習</translation>
    </message>
</context>
<context>
    <name>aubs::train::JsonFile</name>
    <message>
        <source>JSON error at byte %1: %2</source>
        <translation>バイト %1 の JSON エラー: %2</translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation>開けません: %1</translation>
    </message>
    <message>
        <source>%1 bytes: more than the %2 a file of this kind may have</source>
        <translation>%1 バイト: この種のファイルの上限 %2 を超えています</translation>
    </message>
</context>
<context>
    <name>aubs::train::ModelTraining</name>
    <message>
        <source>cannot create the folder</source>
        <translation>フォルダーを作れません</translation>
    </message>
    <message>
        <source>cannot open the training state: %1</source>
        <translation>学習の状態を開けません: %1</translation>
    </message>
    <message>
        <source>a training state of %1 bytes is too large</source>
        <translation>%1 バイトの学習の状態は大きすぎます</translation>
    </message>
    <message>
        <source>cannot create the folder for the training state</source>
        <translation>学習の状態のフォルダーを作れません</translation>
    </message>
    <message>
        <source>GRUNetPack H=%1</source>
        <translation>GRUNetPack H=%1</translation>
    </message>
    <message>
        <source>GRUNetPack (GRU 17 -&gt; %1, Linear -&gt; 52, ReLU) trained by aubs %2 on %3 recordings</source>
        <translation>GRUNetPack（GRU 17 -&gt; %1、Linear -&gt; 52、ReLU）。aubs %2 で %3 収録から学習</translation>
    </message>
    <message>
        <source>: the checkpoint has no such tensor</source>
        <translation>: チェックポイントにそのテンソルがありません</translation>
    </message>
    <message>
        <source>%1 must have shape (%2) for a GRUNetPack of hidden size %3 (17 inputs, 52 outputs)%4</source>
        <translation>隠れ層のサイズ %3 の GRUNetPack（入力 17、出力 52）では %1 の形は (%2) でなければなりません%4</translation>
    </message>
</context>
<context>
    <name>aubs::train::Split</name>
    <message>
        <source>%1 items: at most %2 can be split</source>
        <translation>%1 項目: 分割できるのは最大 %2 項目です</translation>
    </message>
    <message>
        <source>no fractions given</source>
        <translation>割合が指定されていません</translation>
    </message>
    <message>
        <source>the fractions sum to %1; they must sum to 1 (and not exceed it)</source>
        <translation>割合の合計が %1 です。合計は 1 でなければなりません（1 を超えてもいけません）</translation>
    </message>
    <message>
        <source>fraction %1 (%2) is not between 0 and 1</source>
        <translation>割合 %1（%2）が 0 と 1 の間にありません</translation>
    </message>
    <message>
        <source>expected three numbers separated by commas (e.g. 0.7,0.1,0.2), got &apos;%1&apos;</source>
        <translation>カンマ区切りの 3 つの数（例: 0.7,0.1,0.2）が必要ですが、&apos;%1&apos; でした</translation>
    </message>
    <message>
        <source>three fractions are needed (train, validation, test), got %1</source>
        <translation>割合は 3 つ（学習、検証、テスト）必要ですが、%1 つでした</translation>
    </message>
    <message>
        <source>randperm of %1 items: at most %2</source>
        <translation>%1 項目の randperm: 最大 %2 項目です</translation>
    </message>
    <message>
        <source>key %1 is given twice</source>
        <translation>キー %1 が 2 回指定されています</translation>
    </message>
    <message>
        <source>key %1 names no participant (expected &lt;participant&gt;!&lt;volume&gt;!&lt;script&gt;)</source>
        <translation>キー %1 に参加者がありません（&lt;participant&gt;!&lt;volume&gt;!&lt;script&gt; が必要です）</translation>
    </message>
    <message>
        <source>the %1 part is empty (%2 %3 split %4 / %5 / %6)</source>
        <translation>%1 の部分が空です（%2 %3 を %4 / %5 / %6 に分割）</translation>
    </message>
    <message>
        <source>participants</source>
        <translation>参加者</translation>
    </message>
    <message>
        <source>recordings</source>
        <translation>収録</translation>
    </message>
    <message>
        <source>expected an object {&quot;train&quot;: [keys], &quot;validation&quot;: [keys], &quot;test&quot;: [keys]}</source>
        <translation>オブジェクト {&quot;train&quot;: [keys], &quot;validation&quot;: [keys], &quot;test&quot;: [keys]} が必要です</translation>
    </message>
    <message>
        <source>&quot;%1&quot; must be an array of recording keys</source>
        <translation>&quot;%1&quot; は収録キーの配列でなければなりません</translation>
    </message>
    <message>
        <source>&quot;%1&quot;[%2] is not a recording key (a non-empty string)</source>
        <translation>&quot;%1&quot;[%2] は収録キー（空でない文字列）ではありません</translation>
    </message>
    <message>
        <source>key %1 is given twice in &quot;%2&quot;</source>
        <translation>キー %1 が &quot;%2&quot; に 2 回あります</translation>
    </message>
    <message>
        <source>key %1 is in both &quot;%2&quot; and &quot;%3&quot;</source>
        <translation>キー %1 が &quot;%2&quot; と &quot;%3&quot; の両方にあります</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is empty: training needs recordings in every part</source>
        <translation>&quot;%1&quot; が空です: 学習にはすべての部分に収録が必要です</translation>
    </message>
    <message>
        <source>no such file or folder</source>
        <translation>ファイルもフォルダーもありません</translation>
    </message>
    <message>
        <source>more than %1 recordings</source>
        <translation>収録が %1 を超えています</translation>
    </message>
    <message>
        <source>cannot open: %1</source>
        <translation>開けません: %1</translation>
    </message>
    <message>
        <source>a key list of %1 bytes is too large</source>
        <translation>%1 バイトのキーの一覧は大きすぎます</translation>
    </message>
    <message>
        <source>key %1 is given twice (first on line %2)</source>
        <translation>キー %1 が 2 回指定されています（最初は %2 行目）</translation>
    </message>
    <message>
        <source>no recording in this folder has a key &lt;participant&gt;!&lt;volume&gt;!&lt;script&gt;</source>
        <translation>このフォルダーにはキー &lt;participant&gt;!&lt;volume&gt;!&lt;script&gt; を持つ収録がありません</translation>
    </message>
    <message>
        <source>no key in this file (expected one per line)</source>
        <translation>このファイルにキーがありません（1 行に 1 つ必要です）</translation>
    </message>
</context>
<context>
    <name>aubs::train::SweepTable</name>
    <message>
        <source>no &quot;training&quot; record with test metrics: not a model aubs train wrote</source>
        <translation>テストの指標を含む &quot;training&quot; の記録がありません: aubs train が書いたモデルではありません</translation>
    </message>
    <message>
        <source>configuration</source>
        <translation>構成</translation>
    </message>
    <message>
        <source>network</source>
        <translation>ネットワーク</translation>
    </message>
    <message>
        <source>scheduler</source>
        <translation>スケジューラー</translation>
    </message>
    <message>
        <source>batch size</source>
        <translation>バッチサイズ</translation>
    </message>
    <message>
        <source>hidden size</source>
        <translation>隠れ層のサイズ</translation>
    </message>
    <message>
        <source>patience</source>
        <translation>patience</translation>
    </message>
    <message>
        <source>R2</source>
        <translation>R2</translation>
    </message>
    <message>
        <source>RMSE</source>
        <translation>RMSE</translation>
    </message>
    <message>
        <source>activation precision</source>
        <translation>活性化の適合率</translation>
    </message>
    <message>
        <source>recall</source>
        <translation>再現率</translation>
    </message>
</context>
<context>
    <name>aubs::train::TrainingData</name>
    <message>
        <source>%1 frames, its input %2 has %3: the two files of a corrected pair have the same number of frames</source>
        <translation>%1 フレームですが、その入力 %2 には %3 フレームあります: 補正済みペアの 2 つのファイルは同じフレーム数です</translation>
    </message>
    <message>
        <source>%1 frames, fewer than the %2-frame moving average of the paper&apos;s preprocessing needs</source>
        <translation>%1 フレーム: 論文の前処理の %2 フレーム移動平均に必要な数より少ないです</translation>
    </message>
    <message>
        <source>not a folder of corrected pairs: expected au/ and ground_truth/ in it (as `aubs lag --export-aligned DIR` writes them)</source>
        <translation>補正済みペアのフォルダーではありません: その中に au/ と ground_truth/ が必要です（`aubs lag --export-aligned DIR` が書くとおり）</translation>
    </message>
    <message>
        <source>no ground_truth/%1.csv for this input: a recording is missing its ground truth</source>
        <translation>この入力の ground_truth/%1.csv がありません: 収録の正解データが欠けています</translation>
    </message>
    <message>
        <source>no au/%1.csv for this ground truth: a recording is missing its input</source>
        <translation>この正解データの au/%1.csv がありません: 収録の入力が欠けています</translation>
    </message>
    <message>
        <source>no corrected pair in au/ and ground_truth/</source>
        <translation>au/ と ground_truth/ に補正済みペアがありません</translation>
    </message>
    <message>
        <source>more than %1 recordings</source>
        <translation>収録が %1 を超えています</translation>
    </message>
    <message>
        <source>left out, no ARKit capture with its key: %1</source>
        <translation>除外しました。同じキーの ARKit キャプチャがありません: %1</translation>
    </message>
    <message>
        <source>left out, no OpenFace file with its key: %1</source>
        <translation>除外しました。同じキーの OpenFace ファイルがありません: %1</translation>
    </message>
    <message>
        <source>left out, a second file for a key already taken: %1</source>
        <translation>除外しました。すでに使われたキーの 2 つ目のファイルです: %1</translation>
    </message>
    <message>
        <source>no OpenFace file pairs with an ARKit capture of %1 by key</source>
        <translation>キーで %1 の ARKit キャプチャと組になる OpenFace ファイルがありません</translation>
    </message>
    <message>
        <source>left out as the paper&apos;s outlier (%1 OpenFace frames, %2 ARKit frames): %3</source>
        <translation>論文の外れ値として除外しました（OpenFace %1 フレーム、ARKit %2 フレーム）: %3</translation>
    </message>
    <message>
        <source>%1 invalid frames used as read (as the paper did): %2</source>
        <translation>無効な %1 フレームを読んだまま使いました（論文と同じ）: %2</translation>
    </message>
    <message>
        <source>every pair is an outlier: nothing to train on</source>
        <translation>すべてのペアが外れ値です: 学習するものがありません</translation>
    </message>
    <message>
        <source>key %1 is in two parts of the split</source>
        <translation>キー %1 が分割の 2 つの部分にあります</translation>
    </message>
    <message>
        <source>names %1 recordings the data lacks (%2): %3%4</source>
        <translation>データにない %1 収録を指定しています（%2）: %3%4</translation>
    </message>
    <message>
        <source>column %1 appears twice</source>
        <translation>列 %1 が 2 回あります</translation>
    </message>
    <message>
        <source>%1 has no value at frame %2: training needs every value</source>
        <translation>%1 にはフレーム %2 の値がありません: 学習にはすべての値が必要です</translation>
    </message>
    <message>
        <source>the ground truth lacks %1 of the 52 blend shapes: %2</source>
        <translation>正解データに 52 のブレンドシェイプのうち %1 個がありません: %2</translation>
    </message>
    <message>
        <source>column %1 is not one of the 17 AU intensities the model takes (the input of a corrected pair holds AU01_r ... AU45_r only)</source>
        <translation>列 %1 はモデルが受け取る 17 の AU 強度のどれでもありません（補正済みペアの入力は AU01_r ... AU45_r だけです）</translation>
    </message>
    <message>
        <source>channels beyond the 52 blend shapes (%1): every pair must have the same channels, as the export writes them</source>
        <translation>52 のブレンドシェイプ以外のチャンネルがあります（%1）: エクスポートが書くとおり、すべてのペアのチャンネルは同じでなければなりません</translation>
    </message>
    <message>
        <source>the input lacks %1 of the 17 AU intensities: %2</source>
        <translation>入力に 17 の AU 強度のうち %1 個がありません: %2</translation>
    </message>
    <message>
        <source>%1 fields, the header has %2</source>
        <translation>%1 フィールドですが、ヘッダーには %2 フィールドあります</translation>
    </message>
    <message>
        <source>%1 is %2, not a number: training needs every value (the export writes none missing)</source>
        <translation>%1 は %2 で数ではありません: 学習にはすべての値が必要です（エクスポートは欠損を書きません）</translation>
    </message>
    <message>
        <source>empty</source>
        <translation>空です</translation>
    </message>
</context>
</TS>
