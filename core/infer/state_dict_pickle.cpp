#include "core/infer/state_dict_pickle.h"

#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QHash>
#include <cstring>
#include <memory>

namespace aubs::infer {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::infer::StateDictPickle)
};

struct Value;
using ValuePtr = std::shared_ptr<Value>;

// The few kinds of object a state_dict pickle builds. Globals are names, never resolved.
struct Value {
    enum class Kind { None, Bool, Int, Float, String, Tuple, List, Dict, Global, Storage, Tensor };
    Kind kind = Kind::None;
    qint64 integer = 0;
    double real = 0.0;
    QString text;  // String: the string; Global: "module.name"
    std::vector<ValuePtr> items;                        // Tuple, List
    std::vector<std::pair<ValuePtr, ValuePtr>> entries;  // Dict (insertion order, like OrderedDict)
    StorageRef storage;
    TensorRef tensor;
};

QString kindName(Value::Kind k)
{
    switch (k) {
    case Value::Kind::None: return QStringLiteral("None");
    case Value::Kind::Bool: return QStringLiteral("bool");
    case Value::Kind::Int: return QStringLiteral("int");
    case Value::Kind::Float: return QStringLiteral("float");
    case Value::Kind::String: return QStringLiteral("str");
    case Value::Kind::Tuple: return QStringLiteral("tuple");
    case Value::Kind::List: return QStringLiteral("list");
    case Value::Kind::Dict: return QStringLiteral("dict");
    case Value::Kind::Global: return QStringLiteral("global");
    case Value::Kind::Storage: return QStringLiteral("storage");
    case Value::Kind::Tensor: return QStringLiteral("tensor");
    }
    return {};
}

const QString kOrderedDict = QStringLiteral("collections.OrderedDict");
const QString kRebuildTensor = QStringLiteral("torch._utils._rebuild_tensor_v2");
const QString kRebuildParameter = QStringLiteral("torch._utils._rebuild_parameter");

bool isStorageType(const QString &global)
{
    static const QStringList types = {
        QStringLiteral("torch.FloatStorage"), QStringLiteral("torch.DoubleStorage"),
        QStringLiteral("torch.HalfStorage"),  QStringLiteral("torch.BFloat16Storage"),
        QStringLiteral("torch.LongStorage"),  QStringLiteral("torch.IntStorage"),
        QStringLiteral("torch.ShortStorage"), QStringLiteral("torch.CharStorage"),
        QStringLiteral("torch.ByteStorage"),  QStringLiteral("torch.BoolStorage")};
    return types.contains(global);
}

bool isAllowedGlobal(const QString &global)
{
    return global == kOrderedDict || global == kRebuildTensor || global == kRebuildParameter || isStorageType(global);
}

class Machine {
public:
    Machine(const QByteArray &bytes, const QString &path, const QString &entry)
        : m_data(reinterpret_cast<const unsigned char *>(bytes.constData())), m_size(size_t(bytes.size())),
          m_path(path), m_entry(entry)
    {
    }

    // A pickle can build a list or dict that holds itself (BINGET it, then APPEND it to itself);
    // shared_ptr alone would never free such a cycle (fuzz_pth found one). So every container the
    // machine built is emptied when the machine goes, cycles or not; the caller reads the result
    // while the machine lives.
    ~Machine()
    {
        for (const std::weak_ptr<Value> &c : m_containers)
            if (const ValuePtr v = c.lock()) {
                v->items.clear();
                v->entries.clear();
            }
    }
    Machine(const Machine &) = delete;
    Machine &operator=(const Machine &) = delete;

    ValuePtr run();

private:
    [[noreturn]] void fail(const QString &message) const
    {
        throw FileError(m_path, Text::tr("%1, byte %2: %3").arg(m_entry).arg(m_opOffset).arg(message));
    }

    const unsigned char *take(size_t n)
    {
        if (n > m_size - m_pos)
            fail(Text::tr("the pickle ends inside an opcode's argument"));
        const unsigned char *p = m_data + m_pos;
        m_pos += n;
        return p;
    }
    quint64 littleEndian(size_t n)
    {
        const unsigned char *p = take(n);
        quint64 v = 0;
        for (size_t i = 0; i < n; ++i)
            v |= quint64(p[i]) << (8 * i);
        return v;
    }
    QString line()
    {
        const size_t start = m_pos;
        while (m_pos < m_size && m_data[m_pos] != '\n')
            ++m_pos;
        if (m_pos >= m_size)
            fail(Text::tr("a GLOBAL name is not terminated"));
        ++m_pos;
        return QString::fromUtf8(reinterpret_cast<const char *>(m_data + start), qsizetype(m_pos - start - 1));
    }
    QString utf8(size_t n) { return QString::fromUtf8(reinterpret_cast<const char *>(take(n)), qsizetype(n)); }

    static ValuePtr make(Value::Kind kind)
    {
        auto v = std::make_shared<Value>();
        v->kind = kind;
        return v;
    }
    ValuePtr makeContainer(Value::Kind kind)  // a list or dict: items can be added after creation
    {
        ValuePtr v = make(kind);
        m_containers.push_back(v);
        return v;
    }
    static ValuePtr makeInt(qint64 i)
    {
        auto v = make(Value::Kind::Int);
        v->integer = i;
        return v;
    }
    void push(ValuePtr v)
    {
        if (m_stack.size() >= kMaxStack)
            fail(Text::tr("the pickle's stack grows beyond %1 values").arg(kMaxStack));
        m_stack.push_back(std::move(v));
    }
    ValuePtr pop()
    {
        if (m_stack.size() <= (m_marks.empty() ? 0 : m_marks.back()))
            fail(Text::tr("stack underflow"));
        ValuePtr v = std::move(m_stack.back());
        m_stack.pop_back();
        return v;
    }
    ValuePtr &top()
    {
        if (m_stack.size() <= (m_marks.empty() ? 0 : m_marks.back()))
            fail(Text::tr("stack underflow"));
        return m_stack.back();
    }
    // The values pushed since the last MARK, removing them and the mark.
    std::vector<ValuePtr> popToMark()
    {
        if (m_marks.empty())
            fail(Text::tr("no MARK before this opcode"));
        const size_t mark = m_marks.back();
        m_marks.pop_back();
        std::vector<ValuePtr> items(std::make_move_iterator(m_stack.begin() + qsizetype(mark)),
                                    std::make_move_iterator(m_stack.end()));
        m_stack.resize(mark);
        return items;
    }
    ValuePtr tuple(std::vector<ValuePtr> items)
    {
        auto v = make(Value::Kind::Tuple);
        v->items = std::move(items);
        return v;
    }
    void setItems(Value &dict, const std::vector<ValuePtr> &kv)
    {
        if (dict.kind != Value::Kind::Dict)
            fail(Text::tr("SETITEM(S) on a %1, not a dict").arg(kindName(dict.kind)));
        if (kv.size() % 2 != 0)
            fail(Text::tr("SETITEMS with an odd number of values"));
        for (size_t i = 0; i < kv.size(); i += 2)
            dict.entries.emplace_back(kv[i], kv[i + 1]);
    }
    void appendItems(Value &list, const std::vector<ValuePtr> &items)
    {
        if (list.kind != Value::Kind::List)
            fail(Text::tr("APPEND(S) on a %1, not a list").arg(kindName(list.kind)));
        list.items.insert(list.items.end(), items.begin(), items.end());
    }

    void global(const QString &module, const QString &name)
    {
        const QString full = module + QLatin1Char('.') + name;
        if (!isAllowedGlobal(full))
            fail(Text::tr("forbidden global %1: a state_dict needs only OrderedDict, tensor rebuilding and storage "
                    "types; the checkpoint is not loaded").arg(full));
        auto v = make(Value::Kind::Global);
        v->text = full;
        push(v);
    }
    ValuePtr persistentLoad(const ValuePtr &pid);
    ValuePtr reduce(const ValuePtr &callable, const ValuePtr &args);
    std::vector<qint64> intTuple(const ValuePtr &v, const char *what);

    static constexpr size_t kMaxStack = 1'000'000;
    const unsigned char *m_data;
    size_t m_size;
    size_t m_pos = 0;
    size_t m_opOffset = 0;
    QString m_path, m_entry;
    std::vector<ValuePtr> m_stack;
    std::vector<size_t> m_marks;
    QHash<quint32, ValuePtr> m_memo;
    std::vector<std::weak_ptr<Value>> m_containers;
};

std::vector<qint64> Machine::intTuple(const ValuePtr &v, const char *what)
{
    if (v->kind != Value::Kind::Tuple)
        fail(Text::tr("tensor %1 is a %2, expected a tuple of ints").arg(QLatin1String(what), kindName(v->kind)));
    std::vector<qint64> out;
    for (const ValuePtr &i : v->items) {
        if (i->kind != Value::Kind::Int)
            fail(Text::tr("tensor %1 holds a %2, expected ints").arg(QLatin1String(what), kindName(i->kind)));
        out.push_back(i->integer);
    }
    return out;
}

ValuePtr Machine::persistentLoad(const ValuePtr &pid)
{
    // ('storage', torch.FloatStorage, '0', 'cpu', numel)
    const auto &f = pid->items;
    if (pid->kind != Value::Kind::Tuple || f.size() != 5 || f[0]->kind != Value::Kind::String ||
        f[0]->text != QLatin1String("storage") || f[1]->kind != Value::Kind::Global || !isStorageType(f[1]->text) ||
        f[2]->kind != Value::Kind::String || f[3]->kind != Value::Kind::String || f[4]->kind != Value::Kind::Int)
        fail(Text::tr("persistent id is not ('storage', torch.<Type>Storage, key, location, numel)"));
    if (f[4]->integer < 0)
        fail(Text::tr("storage %1 has a negative size").arg(f[2]->text));
    auto v = make(Value::Kind::Storage);
    v->storage = {f[1]->text.mid(6), f[2]->text, f[3]->text, f[4]->integer};
    return v;
}

ValuePtr Machine::reduce(const ValuePtr &callable, const ValuePtr &args)
{
    if (callable->kind != Value::Kind::Global)
        fail(Text::tr("REDUCE on a %1: only allow-listed globals can be called").arg(kindName(callable->kind)));
    if (args->kind != Value::Kind::Tuple)
        fail(Text::tr("REDUCE arguments are a %1, not a tuple").arg(kindName(args->kind)));
    const auto &a = args->items;
    if (callable->text == kOrderedDict) {
        if (!a.empty())
            fail(Text::tr("OrderedDict called with arguments"));
        return makeContainer(Value::Kind::Dict);
    }
    if (callable->text == kRebuildTensor) {
        // (storage, storage_offset, size, stride, requires_grad, backward_hooks[, metadata])
        if (a.size() < 6 || a.size() > 7 || a[0]->kind != Value::Kind::Storage || a[1]->kind != Value::Kind::Int)
            fail(Text::tr("_rebuild_tensor_v2 arguments are not (storage, offset, size, stride, requires_grad, hooks)"));
        auto v = make(Value::Kind::Tensor);
        v->tensor = {a[0]->storage, a[1]->integer, intTuple(a[2], "size"), intTuple(a[3], "stride")};
        if (v->tensor.size.size() != v->tensor.stride.size())
            fail(Text::tr("tensor size and stride have different lengths"));
        return v;
    }
    if (callable->text == kRebuildParameter) {
        // (data, requires_grad, backward_hooks): the parameter's tensor is all inference needs.
        if (a.size() != 3 || a[0]->kind != Value::Kind::Tensor)
            fail(Text::tr("_rebuild_parameter arguments are not (tensor, requires_grad, hooks)"));
        return a[0];
    }
    fail(Text::tr("%1 cannot be called").arg(callable->text));  // storage types are only persistent-id tags
}

ValuePtr Machine::run()
{
    while (m_pos < m_size) {
        m_opOffset = m_pos;
        const unsigned char op = *take(1);
        switch (op) {
        case 0x80: {  // PROTO
            const unsigned proto = *take(1);
            if (proto < 2 || proto > 5)
                fail(Text::tr("pickle protocol %1 is not supported (2 to 5 are)").arg(proto));
            break;
        }
        case 0x95: take(8); break;  // FRAME: a size hint only
        case '.': {                 // STOP
            ValuePtr result = pop();
            return result;
        }
        case '(': m_marks.push_back(m_stack.size()); break;  // MARK
        case 'N': push(make(Value::Kind::None)); break;
        case 0x88:
        case 0x89: {  // NEWTRUE, NEWFALSE
            auto v = make(Value::Kind::Bool);
            v->integer = op == 0x88;
            push(v);
            break;
        }
        case 'K': push(makeInt(qint64(littleEndian(1)))); break;  // BININT1
        case 'M': push(makeInt(qint64(littleEndian(2)))); break;  // BININT2
        case 'J': push(makeInt(qint64(qint32(quint32(littleEndian(4)))))); break;  // BININT
        case 0x8a: {  // LONG1
            const size_t n = *take(1);
            if (n > 8)
                fail(Text::tr("an integer of %1 bytes is too large").arg(n));
            quint64 v = littleEndian(n);
            if (n > 0 && n < 8 && (v >> (8 * n - 1)) & 1)
                v |= ~quint64(0) << (8 * n);  // sign-extend
            push(makeInt(qint64(v)));
            break;
        }
        case 'G': {  // BINFLOAT: big-endian double
            const unsigned char *p = take(8);
            quint64 bits = 0;
            for (int i = 0; i < 8; ++i)
                bits = (bits << 8) | p[i];
            auto v = make(Value::Kind::Float);
            std::memcpy(&v->real, &bits, sizeof bits);
            push(v);
            break;
        }
        case 'X':
        case 0x8c: {  // BINUNICODE, SHORT_BINUNICODE
            const size_t n = op == 'X' ? size_t(littleEndian(4)) : size_t(littleEndian(1));
            auto v = make(Value::Kind::String);
            v->text = utf8(n);
            push(v);
            break;
        }
        case ')': push(make(Value::Kind::Tuple)); break;  // EMPTY_TUPLE
        case 't': push(tuple(popToMark())); break;        // TUPLE
        case 0x85:
        case 0x86:
        case 0x87: {  // TUPLE1..3
            std::vector<ValuePtr> items(size_t(op - 0x84));
            for (size_t i = items.size(); i-- > 0;)
                items[i] = pop();
            push(tuple(std::move(items)));
            break;
        }
        case ']': push(makeContainer(Value::Kind::List)); break;  // EMPTY_LIST
        case '}': push(makeContainer(Value::Kind::Dict)); break;  // EMPTY_DICT
        case 'a': {                                      // APPEND
            ValuePtr item = pop();
            appendItems(*top(), {item});
            break;
        }
        case 'e': {  // APPENDS
            const std::vector<ValuePtr> items = popToMark();
            appendItems(*top(), items);
            break;
        }
        case 's': {  // SETITEM
            ValuePtr value = pop();
            ValuePtr key = pop();
            setItems(*top(), {key, value});
            break;
        }
        case 'u': {  // SETITEMS
            const std::vector<ValuePtr> kv = popToMark();
            setItems(*top(), kv);
            break;
        }
        case 'q': m_memo.insert(quint32(littleEndian(1)), top()); break;  // BINPUT
        case 'r': m_memo.insert(quint32(littleEndian(4)), top()); break;  // LONG_BINPUT
        case 0x94: m_memo.insert(quint32(m_memo.size()), top()); break;   // MEMOIZE
        case 'h':
        case 'j': {  // BINGET, LONG_BINGET
            const quint32 index = quint32(littleEndian(op == 'h' ? 1 : 4));
            const auto it = m_memo.constFind(index);
            if (it == m_memo.constEnd())
                fail(Text::tr("memo entry %1 was never stored").arg(index));
            push(*it);
            break;
        }
        case 'c': {  // GLOBAL "module\nname\n"
            const QString module = line();
            const QString name = line();
            global(module, name);
            break;
        }
        case 0x93: {  // STACK_GLOBAL
            ValuePtr name = pop();
            ValuePtr module = pop();
            if (name->kind != Value::Kind::String || module->kind != Value::Kind::String)
                fail(Text::tr("STACK_GLOBAL needs two strings"));
            global(module->text, name->text);
            break;
        }
        case 'Q': push(persistentLoad(pop())); break;  // BINPERSID
        case 'R': {                                     // REDUCE
            ValuePtr args = pop();
            ValuePtr callable = pop();
            push(reduce(callable, args));
            break;
        }
        case 'b': {  // BUILD: torch sets the state_dict's _metadata attribute this way
            ValuePtr state = pop();
            if (top()->kind != Value::Kind::Dict || (state->kind != Value::Kind::Dict && state->kind != Value::Kind::None))
                fail(Text::tr("BUILD of a %1 with a %2 state: only a dict's metadata may be set")
                         .arg(kindName(top()->kind), kindName(state->kind)));
            break;  // the metadata (module versions) does not affect inference
        }
        default:
            fail(Text::tr("pickle opcode 0x%1%2 is not allowed in a state_dict")
                     .arg(op, 2, 16, QLatin1Char('0'))
                     .arg(op >= 0x20 && op < 0x7f ? QStringLiteral(" ('%1')").arg(QLatin1Char(char(op))) : QString()));
        }
    }
    fail(Text::tr("the pickle has no STOP opcode"));
}

}  // namespace

std::vector<std::pair<QString, TensorRef>> unpickleStateDict(const QByteArray &pickle, const QString &path,
                                                             const QString &entry)
{
    Machine machine(pickle, path, entry);  // alive until the result is read (~Machine empties it)
    const ValuePtr root = machine.run();
    if (root->kind != Value::Kind::Dict)
        throw FileError(path, Text::tr("%1 holds a %2, not a state_dict (a dict of tensors)").arg(entry, kindName(root->kind)));
    std::vector<std::pair<QString, TensorRef>> out;
    for (const auto &[key, value] : root->entries) {
        if (key->kind != Value::Kind::String)
            throw FileError(path, Text::tr("%1: a state_dict key is a %2, not a string").arg(entry, kindName(key->kind)));
        if (value->kind != Value::Kind::Tensor)
            throw FileError(path, Text::tr("%1: %2 is a %3, not a tensor").arg(entry, key->text, kindName(value->kind)));
        out.emplace_back(key->text, value->tensor);
    }
    return out;
}

}  // namespace aubs::infer
