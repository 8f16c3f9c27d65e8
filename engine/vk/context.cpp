#include "vk/context.hpp"

#include "vk/loaded_modules.hpp"

#include "core/error.hpp"
#include "vk/check.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace vedute::vk {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
const char* const kNoDevice = "no Vulkan device: install mesa-vulkan-drivers for CPU rendering";

VkInstance createBareInstance(const std::vector<const char*>& layers,
                              const std::vector<const char*>& extensions, VkResult* result,
                              const void* next = nullptr) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "Vedute";
    app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
    app.pEngineName = "Vedute";
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, next};
    ci.pApplicationInfo = &app;
    ci.enabledLayerCount = uint32_t(layers.size());
    ci.ppEnabledLayerNames = layers.data();
    ci.enabledExtensionCount = uint32_t(extensions.size());
    ci.ppEnabledExtensionNames = extensions.data();
    VkInstance inst = VK_NULL_HANDLE;
    *result = vkCreateInstance(&ci, nullptr, &inst);
    return *result == VK_SUCCESS ? inst : VK_NULL_HANDLE;
}

bool hasLayer(const char* name) {
    uint32_t n = 0;
    vkEnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> layers(n);
    vkEnumerateInstanceLayerProperties(&n, layers.data());
    return std::any_of(layers.begin(), layers.end(),
                       [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance inst) {
    uint32_t n = 0;
    if (vkEnumeratePhysicalDevices(inst, &n, nullptr) != VK_SUCCESS) return {};
    std::vector<VkPhysicalDevice> devs(n);
    vkEnumeratePhysicalDevices(inst, &n, devs.data());
    devs.resize(n);
    return devs;
}

int typeRank(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
        default: return 0;
    }
}

int findQueueFamily(VkPhysicalDevice pd) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> fams(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, fams.data());
    for (uint32_t i = 0; i < n; ++i) {
        VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((fams[i].queueFlags & need) == need && fams[i].timestampValidBits > 0) return int(i);
    }
    for (uint32_t i = 0; i < n; ++i) {
        VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((fams[i].queueFlags & need) == need) return int(i);
    }
    return -1;
}

DeviceInfo describeDevice(VkPhysicalDevice pd, uint32_t index) {
    VkPhysicalDeviceProperties p{};
    vkGetPhysicalDeviceProperties(pd, &p);
    DeviceInfo info{index, p.deviceName, p.deviceType, p.apiVersion, true, {}};
    if (p.apiVersion < VK_API_VERSION_1_3) {
        info.usable = false;
        info.whyNot = "Vulkan 1.3 not supported";
        return info;
    }
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
    vkGetPhysicalDeviceFeatures2(pd, &f2);
    if (!f13.dynamicRendering || !f13.synchronization2) {
        info.usable = false;
        info.whyNot = "dynamicRendering/synchronization2 not supported";
    } else if (!f12.bufferDeviceAddress) {
        info.usable = false;
        info.whyNot = "bufferDeviceAddress not supported";
    } else if (findQueueFamily(pd) < 0) {
        info.usable = false;
        info.whyNot = "no graphics+compute queue";
    }
    return info;
}

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

const char* deviceTypeName(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
        default: return "other";
    }
}

std::vector<DeviceInfo> Context::listDevices() {
    VkResult r;
    VkInstance inst = createBareInstance({}, {}, &r);
    if (!inst) return {};
    std::vector<DeviceInfo> out;
    auto devs = physicalDevices(inst);
    for (uint32_t i = 0; i < devs.size(); ++i) out.push_back(describeDevice(devs[i], i));
    vkDestroyInstance(inst, nullptr);
    return out;
}

Context::Context(const ContextOptions& opts)
    : validate_(opts.validate), quiet_(opts.quiet), forceStaging_(opts.forceStaging),
      loseDeviceAtWait_(opts.loseDeviceAtWait), memoryBudget_(opts.memoryBudget) {
    keepLoadedModules();
    createInstance(opts);
    try {
        std::string want = opts.device;
        if (want.empty()) {
            if (const char* env = std::getenv("VEDUTE_DEVICE")) want = env;
        }
        pickDevice(want);
        createDevice(opts);
    } catch (...) {
        if (messenger_) {
            auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
            if (destroy) destroy(instance_, messenger_, nullptr);
        }
        vkDestroyInstance(instance_, nullptr);
        throw;
    }
}

Context::~Context() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        oneShotPool_.reset();
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                      VkDebugUtilsMessageTypeFlagsEXT,
                                                      const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                      void* user) {
    auto* self = static_cast<Context*>(user);
    bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
    std::string msg = std::string(error ? "vulkan validation error: " : "vulkan validation warning: ") +
                      (data && data->pMessage ? data->pMessage : "");
    if (error) self->validationErrors_.fetch_add(1);
    {
        std::lock_guard<std::mutex> lock(self->messagesMutex_);
        if (self->messages_.size() < 1000) self->messages_.push_back(msg);
    }
    if (!self->quiet_ || error) std::fprintf(stderr, "%s\n", msg.c_str());
    return VK_FALSE;
}

void Context::createInstance(const ContextOptions& opts) {
    std::vector<const char*> layers;
    std::vector<const char*> exts = opts.instanceExtensions;
    if (validate_) {
        if (!hasLayer(kValidationLayer))
            throw Error(std::string("--validate: ") + kValidationLayer +
                        " not found: install vulkan-validationlayers");
        layers.push_back(kValidationLayer);
        exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    const VkValidationFeatureEnableEXT sync = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &sync;
    const bool syncChecks = validate_ && opts.syncValidation;
    if (syncChecks) exts.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);  // provided by the layer
    VkResult r;
    instance_ = createBareInstance(layers, exts, &r, syncChecks ? &features : nullptr);
    if (!instance_) {
        if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
            throw Error(kNoDevice, kExitNoDevice);
        throwResult(r, "vkCreateInstance");
    }
    if (validate_) {
        VkDebugUtilsMessengerCreateInfoEXT ci{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        ci.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                             VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        ci.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        ci.pfnUserCallback = &Context::debugCallback;
        ci.pUserData = this;
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) throw Error("--validate: vkCreateDebugUtilsMessengerEXT unavailable");
        check(create(instance_, &ci, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
    }
}

void Context::pickDevice(const std::string& want) {
    auto devs = physicalDevices(instance_);
    if (devs.empty()) throw Error(kNoDevice, kExitNoDevice);
    std::vector<DeviceInfo> infos;
    for (uint32_t i = 0; i < devs.size(); ++i) infos.push_back(describeDevice(devs[i], i));

    auto listing = [&] {
        std::string s;
        for (const auto& d : infos)
            s += (s.empty() ? "" : ", ") + std::to_string(d.index) + ": " + d.name;
        return s;
    };
    int chosen = -1;
    if (!want.empty()) {
        bool numeric = std::all_of(want.begin(), want.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
        for (const auto& d : infos) {
            bool match = numeric ? std::to_string(d.index) == want
                                 : lower(d.name).find(lower(want)) != std::string::npos;
            if (match) { chosen = int(d.index); break; }
        }
        if (chosen < 0)
            throw Error("--device " + want + ": no such Vulkan device (have " + listing() + ")", kExitNoDevice);
        if (!infos[chosen].usable)
            throw Error("--device " + want + ": " + infos[chosen].name + " is not usable: " + infos[chosen].whyNot,
                        kExitNoDevice);
    } else {
        int best = -1;
        for (const auto& d : infos) {
            if (!d.usable) continue;
            int rank = typeRank(d.type);
            if (rank > best) { best = rank; chosen = int(d.index); }
        }
        if (chosen < 0) {
            throw Error(std::string(kNoDevice) + " (no device supports Vulkan 1.3 with dynamic rendering; have " +
                            listing() + ")", kExitNoDevice);
        }
    }
    physical_ = devs[chosen];
    queueFamily_ = uint32_t(findQueueFamily(physical_));
    vkGetPhysicalDeviceProperties(physical_, &props_);
    vkGetPhysicalDeviceMemoryProperties(physical_, &memProps_);
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES, &driver};
    VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &subgroup};
    vkGetPhysicalDeviceProperties2(physical_, &p2);
    driverName_ = driver.driverName;
    driverInfo_ = driver.driverInfo;
    subgroupArithmetic_ = (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) &&
                          (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT);
}

void Context::createDevice(const ContextOptions& opts) {
    // Query what exists, then enable what Vedute uses and the device has.
    VkPhysicalDeviceVulkan13Features a13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features a12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &a13};
    VkPhysicalDeviceVulkan11Features a11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES, &a12};
    VkPhysicalDeviceFeatures2 avail{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &a11};
    vkGetPhysicalDeviceFeatures2(physical_, &avail);

    VkPhysicalDeviceVulkan13Features e13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    e13.dynamicRendering = VK_TRUE;
    e13.synchronization2 = VK_TRUE;
    e13.maintenance4 = a13.maintenance4;  // needed for 1.3 SPIR-V with subgroup ops
    VkPhysicalDeviceVulkan12Features e12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &e13};
    e12.drawIndirectCount = a12.drawIndirectCount;
    e12.hostQueryReset = a12.hostQueryReset;
    e12.timelineSemaphore = a12.timelineSemaphore;
    e12.scalarBlockLayout = a12.scalarBlockLayout;
    e12.bufferDeviceAddress = VK_TRUE;  // required (checked in describeDevice): vertex pulling
    e12.storageBuffer8BitAccess = a12.storageBuffer8BitAccess;
    e12.shaderInt8 = a12.shaderInt8;
    e12.samplerFilterMinmax = a12.samplerFilterMinmax;
    VkPhysicalDeviceVulkan11Features e11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES, &e12};
    e11.shaderDrawParameters = a11.shaderDrawParameters;
    e11.storageBuffer16BitAccess = a11.storageBuffer16BitAccess;
    VkPhysicalDeviceFeatures2 enable{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &e11};
    const VkPhysicalDeviceFeatures& af = avail.features;
    VkPhysicalDeviceFeatures& ef = enable.features;
    ef.multiDrawIndirect = af.multiDrawIndirect;
    ef.drawIndirectFirstInstance = af.drawIndirectFirstInstance;
    ef.geometryShader = af.geometryShader;
    ef.fillModeNonSolid = af.fillModeNonSolid;
    ef.wideLines = af.wideLines;
    ef.pipelineStatisticsQuery = af.pipelineStatisticsQuery;
    ef.samplerAnisotropy = af.samplerAnisotropy;
    ef.shaderInt64 = af.shaderInt64;
    ef.depthClamp = af.depthClamp;
    features_.geometryShader = af.geometryShader;
    features_.pipelineStatistics = af.pipelineStatisticsQuery;
    features_.drawIndirectCount = a12.drawIndirectCount;
    features_.multiDrawIndirect = af.multiDrawIndirect;
    features_.drawIndirectFirstInstance = af.drawIndirectFirstInstance;
    features_.fillModeNonSolid = af.fillModeNonSolid;
    features_.wideLines = af.wideLines;
    features_.samplerAnisotropy = af.samplerAnisotropy;
    features_.subgroupArithmetic = subgroupArithmetic_;

    float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = queueFamily_;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &enable};
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = uint32_t(opts.deviceExtensions.size());
    dci.ppEnabledExtensionNames = opts.deviceExtensions.data();
    check(vkCreateDevice(physical_, &dci, nullptr, &device_), "vkCreateDevice");
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT | VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pci.queueFamilyIndex = queueFamily_;
    VkCommandPool pool;
    check(vkCreateCommandPool(device_, &pci, nullptr, &pool), "vkCreateCommandPool");
    oneShotPool_ = CommandPool(device_, pool);
}

std::string Context::describe() const {
    return deviceName() + " (" + deviceTypeName(props_.deviceType) + ", " + driverInfo_ + ")";
}

uint32_t Context::memoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                             VkMemoryPropertyFlags preferred) const {
    for (int pass = 0; pass < 2; ++pass) {
        VkMemoryPropertyFlags want = pass == 0 ? (required | preferred) : required;
        for (uint32_t i = 0; i < memProps_.memoryTypeCount; ++i) {
            if ((typeBits & (1u << i)) && (memProps_.memoryTypes[i].propertyFlags & want) == want) return i;
        }
    }
    throw Error("no Vulkan memory type with the required properties");
}

std::vector<std::string> Context::validationMessages() const {
    std::lock_guard<std::mutex> lock(messagesMutex_);
    return messages_;
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
    const std::lock_guard pool(oneShotMutex_);
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = oneShotPool_.get();
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VkCommandBuffer cmd;
    check(vkAllocateCommandBuffers(device_, &ai, &cmd), "vkAllocateCommandBuffers");
    struct FreeCmd {
        VkDevice d; VkCommandPool p; VkCommandBuffer c;
        ~FreeCmd() { vkFreeCommandBuffers(d, p, 1, &c); }
    } freeCmd{device_, oneShotPool_.get(), cmd};

    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
    record(cmd);
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence f;
    check(vkCreateFence(device_, &fci, nullptr, &f), "vkCreateFence");
    Fence fence(device_, f);
    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    submit(si, fence.get());
    waitForFence(f, UINT64_MAX);
}

void Context::submit(const VkSubmitInfo2& info, VkFence fence) {
    const std::lock_guard lock(queueMutex_);
    check(vkQueueSubmit2(queue_, 1, &info, fence), "vkQueueSubmit2");
}

VkResult Context::present(const VkPresentInfoKHR& info) {
    const std::lock_guard lock(queueMutex_);
    return vkQueuePresentKHR(queue_, &info);
}

VkResult Context::waitForFence(VkFence fence, uint64_t timeoutNs) {
    VkResult r = vkWaitForFences(device_, 1, &fence, VK_TRUE, timeoutNs);
    // A simulated loss comes after the real wait, so that the work it
    // reports lost has finished and the teardown is that of an idle device.
    uint32_t n = fenceWaits_.fetch_add(1) + 1;
    if (loseDeviceAtWait_ != 0 && n >= loseDeviceAtWait_) throwDeviceLost("vkWaitForFences");
    if (r != VK_TIMEOUT) check(r, "vkWaitForFences");
    return r;
}

void Context::waitIdle() const {
    const std::lock_guard lock(queueMutex_);
    if (device_) vkDeviceWaitIdle(device_);
}

VkDeviceMemory Context::allocateMemory(const VkMemoryAllocateInfo& info, const char* what) {
    if (memoryBudget_ > 0 && memoryTally_.current() + info.allocationSize > memoryBudget_)
        outOfMemory(what, info.allocationSize, info.memoryTypeIndex);
    VkDeviceMemory m = VK_NULL_HANDLE;
    VkResult r = vkAllocateMemory(device_, &info, nullptr, &m);
    if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
        outOfMemory(what, info.allocationSize, info.memoryTypeIndex);
    if (r != VK_SUCCESS)
        throw Error(std::string(what) + ": cannot allocate " + std::to_string(info.allocationSize >> 20) + " MiB (" +
                    resultName(r) + ")");
    return m;
}

void Context::outOfMemory(const char* what, uint64_t bytes, uint32_t memoryType) const {
    const uint64_t heap = memoryProperties().memoryHeaps[memoryProperties().memoryTypes[memoryType].heapIndex].size;
    const uint64_t limit = memoryBudget_ > 0 ? std::min(memoryBudget_, heap) : heap;
    const uint64_t used = memoryTally_.current();
    const uint64_t left = used < limit ? limit - used : 0;
    auto mib = [](uint64_t b) { return std::to_string((b + (1u << 20) - 1) >> 20); };
    throw Error(std::string(what) + ": does not fit in device memory: needs " + mib(bytes) + " MiB, " + mib(left) +
                    " MiB left of " + mib(limit) + " MiB" + (memoryBudget_ > 0 ? " (the --device-memory budget)" : "") +
                    "; use fewer samples (--msaa 1), a smaller image or city, or render a poster in tiles",
                kExitDeviceMemory);
}

}  // namespace vedute::vk
